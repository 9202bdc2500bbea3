robot:
  radius: 0.4
  mass: 25
  rods:
    count: 10
    stroke: 0.1
    max_force: 50
task:
  type: climb
  step_height: 0.06
limits:
  pivot_land_first: yes please
