name: roll-ideal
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
  max_force: 10.0          # N
objective: min_time        # or min_effort, which needs horizon
horizon: 4.0               # s (fixed final time for min_effort)
transcription:
  intervals: 100
