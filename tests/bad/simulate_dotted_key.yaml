name: t
robot: {radius: 0.4, mass: 25, rods: {count: 10, stroke: 0.1, max_force: 50}}
task: {type: roll, target_roll: 0.5}
simulate:
  contact.penetration: 5e-4
