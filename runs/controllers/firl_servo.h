// The FIRL-DRNN as the grasp stage's servo law (paper Fig. 2 and 3): each servoing camera frame,
//   x  = (s_k - s*_k) / input_scale_px          8 inputs: the Kalman-predicted corners (eq. 6) against the
//                                               reference, in s*'s canonical corner order
//   [velocity_inputs, a variant: 8 more, (ds_k/dt - ds*_k/dt) / velocity_scale_pxps, the Kalman estimate
//    of the corner's own image velocity against the reference's, same order]
//   e  = eq. (14) of those corners, de = e - e(previous servoing frame) (0 when a segment starts)
//   learner.step(x, e, de): critic r(e, de), update crediting the previous action (eq. 8-13), forward
//   qdot_j = clamp(y_j, -1, 1) * output_speed_j  (joint j's Table 1 speed times output_speed_fraction)
// A servo segment is a run of consecutive servoing frames; the learner's episode state (y, z, eq. 8 sums)
// starts afresh with each segment. When e exceeds fallback_err_px the action that led there is punished
// (external reinforcement -1) and the stage re-approaches; on divergence the episode ends.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "control/servo_law.h"
#include "learning/firl_learner.h"
#include "learning/learning_sample.h"

namespace vsgrasp::runs {

/// The net's input count: x, y of the 4 corners' errors (8), and of their velocities with velocity_inputs.
constexpr int firl_input_count(bool velocity_inputs) {
  return (velocity_inputs ? 4 : 2) * control::kNumCorners;
}

struct FirlServoSettings {
  double input_scale_px = 20.0;
  bool velocity_inputs = false;  // the net has 16 inputs (errors, then velocities) instead of 8
  double velocity_scale_pxps = 40.0;
  control::Vector5d output_speed_radps = control::Vector5d::Ones();
  double fallback_err_px = 60.0;
};

/// One learning step, for learning_curve.csv.
using learning::LearningSample;

class FirlServo : public control::ServoLaw {
 public:
  /// `learner` is not owned; it must outlive the servo. noise_seed seeds the exploration noise.
  FirlServo(learning::FirlLearner& learner, const FirlServoSettings& settings, std::uint64_t noise_seed);

  control::ServoCommand command(const control::IbvsOutput& ibvs, double t_s) override;
  void pause(double t_s) override;

  const std::vector<LearningSample>& samples() const { return samples_; }
  int fallbacks() const { return fallbacks_; }
  int segments() const { return segments_; }

 private:
  learning::FirlLearner& learner_;
  FirlServoSettings settings_;
  std::mt19937_64 rng_;
  Eigen::VectorXd x_;
  bool in_segment_ = false;
  double prev_err_px_ = 0.0;
  int fallbacks_ = 0, segments_ = 0;
  std::vector<LearningSample> samples_;
};

}  // namespace vsgrasp::runs
