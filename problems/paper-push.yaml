# Roll the paper's (Zevering et al., 2024) robot half a radian forward with its own (corrected) equations, in minimum time:
# the paper-faithful model (src/model/paper_model.h), a comparison model that keeps the paper's errata E3, E4, E9
# and E11 (errata E5-E8 corrected; `model: paper` uses the equations exactly as printed).
# Which rod pushes when is decided by the optimiser (F_i gap_i <= eps m g r_m, homotopy on eps).
name: paper-push
robot:
  radius: 0.4              # m (paper: r_m = 0.4 m)
  mass: 25.0               # kg (paper: m = m_robot = 25 kg)
  inertia: 1.6             # kg m^2 (paper: I = 2/5 m r_m^2 = 1.6, solid ball)
  rods:
    count: 10              # our choice: ceil(2 pi / zeta_max) = 10 rods reach the ground at every roll angle
    phase: 0.0             # rad, rod 0 points straight down at the start (our choice)
    moving_mass: 0.1       # kg per rod (paper: m_lever = 0.1 kg)
    stroke: 0.1            # m (paper: l_max = 0.1 m)
    max_speed: 0.1         # m/s (our choice, as in problems/roll.yaml; the paper plots several speeds)
    max_force: 50.0        # N (our choice, as in problems/roll.yaml; below the lift-off bound m g cos(zeta_max))
world:
  gravity: 9.81            # m/s^2 (Earth, as in the paper's test case)
  friction:
    sphere: 1.0            # the paper's grip fraction mu_rs in [0, 1] (paper: 1 = no slip, its test case)
    tip: 1.0               # the paper's rod-tip grip fraction mu_sPole in [0, 1] (paper: 1)
task:
  type: roll
  target_roll: 0.5         # rad (our choice; 0.2 m of rolling)
  end_at_rest: true
model: paper-corrected
objective: min_time
horizon: 30.0              # s, upper bound on the final time
transcription:
  method: trapezoid
  intervals: 20
  refine_passes: 3         # split intervals until every constraint holds within 1e-4 of its scale between points
