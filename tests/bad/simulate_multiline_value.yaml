# a simulate value that a plain scalar carries over two lines (found by the fuzzer: printed back, its second
# line read as another key)
name: t
robot: {radius: 0.4, mass: 25, rods: {count: 10, stroke: 0.1, max_force: 50}}
task: {type: roll, target_roll: 0.5}
simulate:
  contact:
    penetration: 5e-4         A
