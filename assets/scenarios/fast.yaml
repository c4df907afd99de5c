# Five times the paper's speed: 50 mm/s straight line in XY.
name: fast
motion:
  type: line
  speed_mps: 0.050
  direction_deg: {min: 0, max: 360}
workspace:
  path_check_s: 8   # 0.4 m of travel must stay within reach: headings come out near-tangential
