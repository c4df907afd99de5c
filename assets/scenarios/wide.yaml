# The paper's 10 mm/s motion over a wide workspace: the cube starts anywhere in +-120 degrees of azimuth
# about J1 at 0.38-0.55 m and must stay within +-135 degrees at 0.36-0.56 m (the arm's top-down reach
# at the grasp stage's heights is 0.35-0.562 m, docs/facts.md). The search sweeps the
# scenario's start band (docs/closed_loop.md), not a fixed +-40 degrees.
name: wide
workspace:
  start_azimuth_deg: {min: -120, max: 120}
  reach_azimuth_deg: 135
  start_radius_m: {min: 0.38, max: 0.55}
  reach_radius_m: {min: 0.36, max: 0.56}
# The look of the published figures: flat shading, a green top face and the top-colour detector (new
# scenarios default to a lit scene with shadows, a one-colour cube and the model detector).
scene:
  lighting: flat
  cube_top_rgb: [0.1, 0.8, 0.2]
perception:
  method: top_colour
