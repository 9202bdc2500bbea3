base: ../data/ideal.yaml
