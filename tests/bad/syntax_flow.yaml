robot: {radius: 0.4, mass: 25
task:
  type: roll
