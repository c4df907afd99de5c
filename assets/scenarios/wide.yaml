# The paper's 10 mm/s motion with the cube starting anywhere in +-100 degrees of azimuth about J1 (the
# allowed start band is +-140): the search sweeps the scenario's start band (controller, docs/closed_loop.md),
# not a fixed +-40 degrees.
name: wide
workspace:
  start_azimuth_deg: {min: -100, max: 100}
  reach_azimuth_deg: 125
