base: ../data/ideal.yaml
overrides: [transcription.intervals, 10]
axes:
  robot.mass: [1, 2]
