base: ../data/ideal.yaml
overrides:
  transcription.intervals: many
axes:
  robot.mass: [1, 2]
