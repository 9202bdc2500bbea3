robot:
  radius: 0.4 # ÿ
