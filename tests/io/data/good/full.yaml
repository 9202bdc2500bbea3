# Every key set, none to its default (flow style and YAML 1.1 booleans on purpose).
name: full_Test-1.b
robot:
  radius: 0.3          # m
  mass: 12             # kg, an integer is fine for a float
  inertia: 0.9e0       # kg m^2
world: {gravity: 1.62} # the Moon
task:
  type: roll
  distance: 2.5
model: "ideal-push"
limits:
  max_force: +4.5
objective: min_effort
horizon: 6
transcription:
  method: hermite-simpson
  intervals: 250
solver:
  tol: 1e-7
  homotopy_tol: 2.5e-6
  max_iter: 500
  print_level: 5
  max_cpu_time: 30.5
  hessian: limited-memory
  derivative_test: yes
