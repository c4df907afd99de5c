# Constant acceleration: starts at 5 mm/s and speeds up by 4 mm/s^2 along its heading.
name: accel
motion:
  type: accel
  speed_mps: 0.005
  accel_mps2: 0.004
  direction_deg: {min: 0, max: 360}
