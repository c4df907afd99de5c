# A circle of 60 mm radius through the start point, 10 mm/s along it.
name: circle
motion:
  type: circle
  speed_mps: 0.010
  circle_radius_m: 0.06
