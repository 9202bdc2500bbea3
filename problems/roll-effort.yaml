name: roll-effort
robot:
  radius: 0.4              # m
  mass: 25.0               # kg
  inertia: 1.6             # kg m^2 about the centre (default: 2/5 m r^2)
world:
  gravity: 9.81            # m/s^2
task:
  type: roll
  distance: 1.0            # m, rest to rest
model: ideal-push
limits:
  max_force: 20.0          # N: above the unconstrained optimum's peak 6 m_eff D / T^2 = 13.1 N, so the bound stays inactive
objective: min_effort      # integral of F^2 dt at the fixed horizon
horizon: 4.0               # s (fixed final time for min_effort)
transcription:
  intervals: 100
