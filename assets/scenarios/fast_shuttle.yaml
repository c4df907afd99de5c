# shuttle.yaml at 200 mm/s: every heading, the tray reversing where its line leaves the reach band (a
# shuttle table). The grasp stage meets the cube by interception (docs/closed_loop.md).
name: fast_shuttle
motion:
  type: line
  speed_mps: 0.200
  direction_deg: {min: 0, max: 360}
workspace:
  boundary: shuttle
# the look of the published figures: flat shading, a green top face, the top-colour detector
scene:
  lighting: flat
  cube_top_rgb: [0.1, 0.8, 0.2]
perception:
  method: top_colour
