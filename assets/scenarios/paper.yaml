# The paper's set-up (Jun & Sim, section 4): a 50x50x30 mm cube moving in the XY plane at 10 mm/s,
# start and heading drawn per episode, camera at Ts = 0.02 s. Every key is optional; see
# docs/scenarios.md for all keys, defaults and allowed ranges.
name: paper
cube:
  size_m: [0.05, 0.05, 0.03]
  mass_kg: 0.1
  friction: 1.0
  yaw_deg: {min: -45, max: 45}
motion:
  type: line
  speed_mps: 0.010
  direction_deg: {min: 0, max: 360}
camera:
  width: 640
  height: 480
  fov_y_deg: 60
  rate_hz: 50
# The look of the published figures: flat shading, a green top face and the top-colour detector (new
# scenarios default to a lit scene with shadows, a one-colour cube and the model detector).
scene:
  lighting: flat
  cube_top_rgb: [0.1, 0.8, 0.2]
perception:
  method: top_colour
