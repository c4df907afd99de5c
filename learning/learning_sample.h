// One learning step of the FIRL learner as the learning curve records it (learning_curve.csv, Fig. 6).
#pragma once

namespace vsgrasp::learning {

struct LearningSample {
  long long step = 0;  // the learner's step count after this step
  double time_s = 0, err_px = 0, derr_px = 0, reinforcement = 0, sigma = 0, max_abs_weight = 0;
};

}  // namespace vsgrasp::learning
