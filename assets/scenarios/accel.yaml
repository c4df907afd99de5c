# Constant acceleration: starts at 5 mm/s and speeds up by 4 mm/s^2 along its heading.
name: accel
motion:
  type: accel
  speed_mps: 0.005
  accel_mps2: 0.004
  direction_deg: {min: 0, max: 360}
# The look of the published figures: flat shading, a green top face and the top-colour detector (new
# scenarios default to a lit scene with shadows, a one-colour cube and the model detector).
scene:
  lighting: flat
  cube_top_rgb: [0.1, 0.8, 0.2]
perception:
  method: top_colour
