# The paper's motion (10 mm/s straight line, Ts = 0.02 s) seen through a camera that looks like a camera:
# a lit scene with shadows and a light drawn per episode, a one-colour cube (no special top colour), and
# the noise and blur of a cheap USB camera indoors. The figures and why: docs/sensor.md, "realistic.yaml".
name: realistic
cube:
  size_m: [0.05, 0.05, 0.03]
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
  exposure_s: 0.010    # indoor auto-exposure at 50 frames/s: 10 ms
  shot_noise: true     # 8 e- per grey level (analog gain up indoors): sigma 4 at mid grey ...
  gain_e_per_dn: 8
  read_noise_e: 16     # ... plus 2 grey levels of read noise
scene:
  lighting: lit
  light_elevation_deg: {min: 50, max: 85}   # a ceiling light, anywhere around the cell
  light_azimuth_deg: {min: 0, max: 360}
  light_intensity: {min: 0.8, max: 1.2}
  ambient: 0.35
  diffuse: 0.65
  specular: 0.1
  shadows: true
  cube_rgb: [0.8, 0.15, 0.1]
  cube_top_rgb: same                        # one colour on every face
perception:
  method: model   # the cube fitted to its silhouette: the hand's shadow on the top does not matter
