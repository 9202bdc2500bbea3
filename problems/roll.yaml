# Roll the paper's robot one radian forward on flat ground with its ten rods, in minimum time.
# Which rod pushes when is decided by the optimiser (contact-implicit, homotopy on the complementarity relaxation).
name: roll
robot:
  radius: 0.4              # m (paper: r_m = 0.4 m)
  mass: 25.0               # kg (paper)
  inertia: 1.6             # kg m^2 = 2/5 m r^2 (paper's solid ball)
  rods:
    count: 10              # ceil(2 pi / zeta_max) = 10 rods give continuous pushing for a 0.1 m stroke
    phase: 0.0             # rad, rod 0 points straight down at the start
    moving_mass: 0.1       # kg per rod (paper's m_lever)
    stroke: 0.1            # m (paper's l_max)
    max_speed: 0.1         # m/s (our choice: a small linear actuator)
    max_force: 50.0        # N (our choice; below the Earth lift-off bound M g cos(zeta_max) = 196 N)
world:
  gravity: 9.81            # m/s^2 (Earth: the lab test)
  friction:
    sphere: 0.5
    tip: 0.5
limits:
  touchdown_time: 0.35     # s: a tip slows to 0.02 m/s + gap / 0.35 s as it nears the ground (default 0.1). The plant's
                           # ground gives under the shell, so tips meet it a few mm early. Measured on this roll: at
                           # 0.1 s the plan (4.338 s) fails its replay (rod 0 lags 5.4 mm); at 0.3 s (4.60632 s) it
                           # verifies and 19 of 20 samples of a +-10 % friction, +-5 % mass spread do (one has rod 8
                           # land at 0.0502 m/s); at 0.35 s (4.61819 s) all 20 do, at +-20 % too, and so do 200 of
                           # 200 more (seeds 2 and 3, 50 samples each, friction +-10 % and +-20 %); 4.62262 s with the
                           # between-points back-off of the force ceiling (docs/ocp.md 5d), the same counts
task:
  type: roll
  target_roll: 1.0         # rad (0.4 m of travel)
  end_at_rest: true
objective: min_time
horizon: 30.0              # s, upper bound on the final time
transcription:
  method: trapezoid
  intervals: 40
