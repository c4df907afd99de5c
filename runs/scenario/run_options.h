// Options of `vsgrasp run` that are not part of the scenario (how to run, not what to simulate).
#pragma once

#include <string>

namespace vsgrasp::runs {

struct RunOptions {
  std::string controller = "ibvs";   // ibvs (closed loop from images) | oracle (ground-truth upper bound)
  std::string predictor = "kalman";  // none | kalman (closed-loop controllers only)
  int frames_every = 0;              // export every K-th camera frame as PNG (0: none)
  bool video = false;                // episode_NNNN/eye.mp4 and overview.mp4: every camera frame, H.264
  bool log_steps = false;            // trajectory.csv at every physics step instead of every frame
  bool write_trajectory = true;      // trajectory.csv (and plot.png); `vsgrasp train` turns it off
  bool fig7 = false;                 // episode_NNNN/fig7.png: first and last servoing frame (paper Fig. 7)
  bool record_servo = false;         // episode_NNNN/servo_frames.jsonl: every servo frame and its command
  // --controller firl
  std::string rule;     // paper | srv; empty: the scenario's controller.firl.rule
  std::string weights;  // weights file; empty: assets/firl/<rule>.weights; "untrained": fresh random net
  bool freeze = false;  // no weight updates, no exploration noise
};

}  // namespace vsgrasp::runs
