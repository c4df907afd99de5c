// Options of `vsgrasp run` that are not part of the scenario (how to run, not what to simulate).
#pragma once

#include <string>

namespace vsgrasp::runs {

struct RunOptions {
  std::string controller = "ibvs";  // ibvs (closed loop from images) | oracle (ground-truth upper bound)
  std::string predictor = "kalman";   // none | kalman (closed-loop controllers only)
  int frames_every = 0;               // export every K-th camera frame as PNG (0: none)
  bool log_steps = false;             // trajectory.csv at every physics step instead of every frame
};

}  // namespace vsgrasp::runs
