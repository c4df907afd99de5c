# Five times the paper's speed: 50 mm/s straight line in XY.
name: fast
motion:
  type: line
  speed_mps: 0.050
  direction_deg: {min: 0, max: 360}
workspace:
  path_check_s: 8   # 0.4 m of travel must stay within reach: headings come out near-tangential
# The look of the published figures: flat shading, a green top face and the top-colour detector (new
# scenarios default to a lit scene with shadows, a one-colour cube and the model detector).
scene:
  lighting: flat
  cube_top_rgb: [0.1, 0.8, 0.2]
perception:
  method: top_colour
