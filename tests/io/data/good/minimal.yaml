# Only the required keys: everything else takes its default.
# name defaults to the file name (minimal).

robot:
  radius: 0.4
  mass: 25
task:
  type: roll
  distance: 1.0
limits:
  max_force: 10.0
