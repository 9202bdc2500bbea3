base: ../data/ideal.yaml
axes:
  task.type: [roll, climb]
