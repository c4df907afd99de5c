# A straight conveyor at 100 mm/s: the tray runs on a line of any heading through the workspace and does
# not come back. Start and heading are redrawn until the line stays in the arm's reach band for
# workspace.path_check_s (4 s, 40 cm of belt), so every drawn episode can be met; summary.json's
# heading_deg_histogram and draws_per_episode show which headings that leaves (near-tangential ones).
# The grasp stage meets the cube by interception (docs/closed_loop.md).
name: conveyor
motion:
  type: line
  speed_mps: 0.100
  direction_deg: {min: 0, max: 360}
workspace:
  boundary: redraw
  path_check_s: 4
# the look of the published figures: flat shading, a green top face, the top-colour detector
scene:
  lighting: flat
  cube_top_rgb: [0.1, 0.8, 0.2]
perception:
  method: top_colour
