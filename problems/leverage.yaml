# Roll half a radian by leverage only: the rods never touch the ground; extending them on the forward side moves the
# centre of mass ahead of the contact point and gravity rolls the sphere (the paper's "Leverage" section).
name: leverage
robot:
  radius: 0.4              # m (paper)
  mass: 25.0               # kg (paper)
  inertia: 1.6             # kg m^2 (paper)
  rods:
    count: 10
    phase: 0.3141592653589793 # rad = pi/10, half the rods' spacing: the sphere starts between two feet. Measured from
                           # phase 0 (a retracted foot flush under the resting sphere): the plan (7.50388 s) fails its
                           # replay, 0.264 rad past the target, because the plant's flush foot shares the sphere's load
                           # and pushes it as it rolls off (docs/simulation.md); from here it verifies
    moving_mass: 0.1       # kg per rod (paper's m_lever)
    stroke: 0.1            # m (paper's l_max)
    max_speed: 0.1         # m/s
    max_force: 50.0        # N
world:
  gravity: 9.81            # m/s^2 (Earth)
task:
  type: roll
  target_roll: 0.5         # rad
  end_at_rest: true
  leverage_only: true      # no rod may push on the ground
objective: min_time
horizon: 60.0
transcription:
  intervals: 40
  refine_passes: 3         # split intervals until every constraint holds within 1e-4 of its scale between points
