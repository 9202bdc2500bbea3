base: ../data/ideal.yaml
axes:
  transcription.intervals: {from: 10, to: 11, steps: 3}
