# A two-cell suite for the report's tests: short episodes, so that `still` times out quickly and one of
# the two ibvs episodes of base runs out of time during its hold (a failed example beside a successful one).
name: report-fixture
version: 1
splits:
  test: {seed: 1003, episodes: 2}
cells:
  - name: base
    axis: base
    description: paper.yaml, its own cube speed, 8.5 s episodes
    scenario: ../../assets/scenarios/paper.yaml
    set: [episode_timeout_s=8.5]
  - name: fast
    axis: speed
    description: paper.yaml at 4 cm/s
    scenario: ../../assets/scenarios/paper.yaml
    set: [episode_timeout_s=10, motion.speed_mps=0.04]
