# obstacle.yaml's climb with a fixed order of pushes: roll 0.2 m to a 6 cm step on the Moon, hit its edge, pivot over
# it. The order is derived from the geometry and the statics (docs/problem-format.md, "Scheduled contact mode"):
# coast, rod 0, rod 9, coast into the edge; after the impact a coast, rod 9, a coast onto the top. One phase per push,
# durations optimised, no complementarity and so no homotopy: a single solve.
name: climb-scheduled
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
  intervals: 10            # per phase, 7 phases. Measured: 12 per phase give 3.41356 s (129 its), 20 give 3.39669 s
                           # (303 its, 23 s CPU, tol 1e-8); both verify
  refine_passes: 0         # unrefined, as obstacle.yaml
limits:
  friction_margin: 0.3     # friction use <= 0.7 at the shell and the edge (default 0.1: the rolling shell slips in the
                           # replay once the plan falls behind)
  touchdown_time: 0.3      # s, as in obstacle.yaml: tips slow down earlier before they land
  speed_margin: 0.3        # the plan's rod speeds stay within 0.7 max_speed = 0.14 m/s (default 0.1: 0.18 m/s). After
                           # the edge impact the plant's rod 9 runs faster than the plan to keep its foot down; with
                           # 0.1 (3.40278 s) 10 of 20 samples of a +-10 % friction, +-5 % mass spread verify (most
                           # with rod 9 over 0.22 m/s or landing at 0.05 m/s), with 0.3 (3.50796 s) 19 of 20 do, and
                           # 92 of 100 with seeds 2 and 3 (0.1: 58); 0.25 and 0.28: 19, 0.35: 16, 0.4: 15. Measured
                           # before limits.pivot_push_start (default 0.5): with it 3.57265 s, 20 of 20, 99 of 100;
                           # with the between-points back-off as well (docs/ocp.md 5d) 3.57914 s, 20 of 20, 99 of 100
  pivot_land_first: true   # in the pivot a rod pushes only once its foot is down at the point before: no force
                           # ramped in while the foot is in the air (which the firmware table cannot play)
contact:
  sequencing: scheduled    # schedule: auto (the default; a climb's schedule is always derived)
solver:
  tol: 1.0e-7              # Ipopt's tol (default 1e-9). The primal infeasibility stops at 1e-8, the size of Ipopt's
                           # bound relaxation, and the dual at 3e-8: with 1e-8 the solve ends "acceptable" after 137
                           # its instead of 111, at the same optimum to 6 digits
