# vsgrasp-v1: the benchmark suite of dynamic visual grasping (docs/bench.md). Each cell is a base scenario
# with overrides; one axis moves away from the paper's set-up per cell (base: paper.yaml, a 10 mm/s line,
# the published flat look, the paper's start band). Tune on `dev`, report on `test`.
# Changing a cell, a seed or a count changes the suite hash: raise `version` with it.
name: vsgrasp-v1
version: 1
description: one-axis-at-a-time variations of the paper's set-up, from cube speed to clutter
# every cell: an episode that has not grasped after 20 s of simulated time is a timeout (a successful
# episode of the shipped controllers, hold included, takes 7-10 s)
set: [episode_timeout_s=20]
splits:
  dev: {seed: 1000, episodes: 20}
  test: {seed: 2000, episodes: 50}
cells:
  - name: base
    axis: base
    description: the paper's set-up (10 mm/s line, flat look, paper start band)
    scenario: ../scenarios/paper.yaml
  - name: speed-050
    axis: speed
    description: 50 mm/s line
    scenario: ../scenarios/fast.yaml
  - name: speed-100
    axis: speed
    description: 100 mm/s, shuttling at the edge of reach
    scenario: ../scenarios/shuttle.yaml
    set: [motion.speed_mps=0.1, name=speed-100]
  - name: speed-200
    axis: speed
    description: 200 mm/s, shuttling at the edge of reach
    scenario: ../scenarios/fast_shuttle.yaml
  - name: motion-accel
    axis: motion
    description: accelerating line, 5 mm/s + 4 mm/s^2
    scenario: ../scenarios/accel.yaml
  - name: motion-circle
    axis: motion
    description: a 60 mm circle at 10 mm/s
    scenario: ../scenarios/circle.yaml
  - name: motion-shuttle
    axis: motion
    description: 50 mm/s back and forth across the reach band
    scenario: ../scenarios/shuttle.yaml
  - name: motion-conveyor
    axis: motion
    description: a 100 mm/s conveyor line
    scenario: ../scenarios/conveyor.yaml
  - name: look-lit
    axis: look
    description: the paper's set-up lit, with shadows
    scenario: ../scenarios/paper.yaml
    set: [scene.lighting=lit, scene.shadows=true, name=look-lit]
  - name: look-realistic
    axis: look
    description: lit, one-colour cube, shot and read noise, 10 ms motion blur
    scenario: ../scenarios/realistic.yaml
  - name: start-wide
    axis: start
    description: starts anywhere within +-120 deg of the arm's front
    scenario: ../scenarios/wide.yaml
  - name: cube-coulomb
    axis: cube
    description: 0.4 kg at friction 0.2, near the grip's Coulomb limit
    scenario: ../scenarios/paper.yaml
    set: [cube.mass_kg=0.4, cube.friction=0.2, name=cube-coulomb]
  - name: cube-small
    axis: cube
    description: a 36 x 36 x 24 mm cube
    scenario: ../scenarios/paper.yaml
    set: ["cube.size_m=[0.036, 0.036, 0.024]", name=cube-small]
  - name: clutter-other
    axis: clutter
    description: a yellow box resting on the table beside the tray
    scenario: ../scenarios/paper.yaml
    set: [clutter.boxes=1, clutter.colour=other, name=clutter-other]
  - name: clutter-twin
    axis: clutter
    description: a box of the cube's own colours (green top) resting on the table beside the tray
    scenario: ../scenarios/paper.yaml
    set: [clutter.boxes=1, clutter.colour=cube, name=clutter-twin]
  - name: clutter-moving
    axis: clutter
    description: a yellow box sliding past on a line of its own at 10-30 mm/s
    scenario: ../scenarios/paper.yaml
    set: [clutter.boxes=1, clutter.colour=other, clutter.motion=line, "clutter.speed_mps={min: 0.01, max: 0.03}", name=clutter-moving]
