# Climb a 6 cm step on the Moon: roll 0.2 m to the step, hit its edge (inelastic impact), pivot over it with the rods.
# Which rod pushes when is decided by the optimiser (contact-implicit, homotopy on the complementarity relaxation).
name: obstacle
robot:
  radius: 0.4              # m (paper: r_m = 0.4 m)
  mass: 25.0               # kg (paper)
  inertia: 1.6             # kg m^2 = 2/5 m r^2 (paper's solid ball)
  rods:
    count: 10              # ceil(2 pi / zeta_max) = 10 rods give continuous pushing for a 0.1 m stroke
    phase: 0.2             # rad: the sphere starts between two feet (a retracted foot straight down carries load in
                           # the compliant plant and pushes the sphere as it rolls off it)
    moving_mass: 0.1       # kg per rod (paper's m_lever)
    stroke: 0.1            # m (paper's l_max); a climb needs stroke > step height
    max_speed: 0.2         # m/s (our choice). After the edge impact the supporting rod must extend at up to
                           # 0.17 m/s to keep its foot down while the sphere rises: with 0.1 m/s the plan lifts the
                           # foot off and lands it again under load, which the replay cannot follow, and with
                           # limits.pivot_land_first the homotopy ends locally infeasible; 0.15 m/s fails the replay
                           # (rod 9 at 0.172 m/s)
    max_accel: 1.0         # m/s^2 (our choice)
    max_force: 50.0        # N (our choice; `tldropt check` puts the static force to start the pivot from rest at 18.1 N)
world:
  gravity: 1.62            # m/s^2, the Moon
  friction:
    sphere: 0.5            # regolith on the shell (our choice)
    tip: 0.0               # rod feet on low-friction skids: forward tip friction pushes the sphere along the edge,
                           # and with 0.1 the climb needs twice the force (measured), with 0.2 it is infeasible
    edge: 0.9              # shell on the rock edge (our choice)
task:
  type: climb
  step_height: 0.06        # m
  step_distance: 0.2       # m the centre travels before the sphere touches the edge
  margin: 0.0              # m: the centre of mass ends at or beyond the edge when the sphere lands on the top
  arrive_at_rest: false    # meeting the edge moving is an impact (angular momentum about the edge conserved)
objective: min_time
horizon: 60.0              # s, upper bound on each phase's duration
transcription:
  method: trapezoid
  intervals: 20            # per phase (roll to the edge, pivot)
  refine_passes: 0         # unrefined. Measured on this problem: 1 pass (40 -> 108 intervals) gives 4.00188 s,
                           # 991 its, 56 s CPU, still 0.017 of scale between the points (a tip's approach row), and
                           # that plan fails its replay (rod 8 lands on the step's top at 0.06 m/s)
limits:
  friction_margin: 0.3     # friction use <= 0.7 at the shell and the edge (default 0.1: the rolling shell slips in the
                           # replay once the plan falls behind)
  touchdown_time: 0.3      # s, as in roll.yaml: tips slow down earlier before they land (0.1: a touch-down at
                           # 0.055 m/s in the replay, limit 0.05)
  pivot_land_first: true   # in the pivot a rod pushes only once its foot is down at the point before: no force
                           # ramped in while the foot is in the air (which the firmware table cannot play)
solver:
  tol: 1.0e-8              # Ipopt's tol on the last rung (default 1e-9). Here the pivot's primal infeasibility stops at
                           # 1e-8, the size of Ipopt's bound relaxation, and with 1e-9 the last rung ends "acceptable"
                           # after 14 more its (56 instead of 42) at the same optimum to 9 digits
