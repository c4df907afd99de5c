# A circle of 60 mm radius through the start point, 10 mm/s along it.
name: circle
motion:
  type: circle
  speed_mps: 0.010
  circle_radius_m: 0.06
# The look of the published figures: flat shading, a green top face and the top-colour detector (new
# scenarios default to a lit scene with shadows, a one-colour cube and the model detector).
scene:
  lighting: flat
  cube_top_rgb: [0.1, 0.8, 0.2]
perception:
  method: top_colour
