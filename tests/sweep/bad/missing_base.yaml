axes:
  robot.mass: [1, 2]
