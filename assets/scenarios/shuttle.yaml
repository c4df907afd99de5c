# fast.yaml's 50 mm/s straight line with every heading in 0-360 degrees: instead of redrawing until the path
# stays in reach (which keeps only near-tangential headings at this speed), the tray runs to where the line
# through the start leaves the reach band and reverses there, like a shuttle table (workspace.boundary).
name: shuttle
motion:
  type: line
  speed_mps: 0.050
  direction_deg: {min: 0, max: 360}
workspace:
  boundary: shuttle
# The look of the published figures: flat shading, a green top face and the top-colour detector (new
# scenarios default to a lit scene with shadows, a one-colour cube and the model detector).
scene:
  lighting: flat
  cube_top_rgb: [0.1, 0.8, 0.2]
perception:
  method: top_colour
