#include "runs/controllers/firl_servo.h"

#include <algorithm>

namespace vsgrasp::runs {

FirlServo::FirlServo(learning::FirlLearner& learner, const FirlServoSettings& settings,
                     std::uint64_t noise_seed)
    : learner_(learner),
      settings_(settings),
      rng_(noise_seed),
      x_(Eigen::VectorXd::Zero(firl_input_count(settings.velocity_inputs))) {}

void FirlServo::pause(double) { in_segment_ = false; }

control::ServoCommand FirlServo::command(const control::IbvsOutput& ibvs, double t_s) {
  control::ServoCommand cmd;
  bool all = ibvs.status == control::ControlStatus::kOk && ibvs.order_valid;
  for (bool u : ibvs.used) all = all && u;
  if (!all) {  // the net needs all four corners (the predictor bridges short gaps)
    cmd.kind = control::ServoCommand::Kind::kFallback;
    in_segment_ = false;
    return cmd;
  }
  // x: s - s* (and ds/dt - ds*/dt) in s*'s corner order (canonical, the same every episode), scaled
  for (int k = 0; k < control::kNumCorners; ++k) {
    const int i = ibvs.reference_order[k];
    const Eigen::Vector2d d = (ibvs.features_px[i] - ibvs.reference_px[i]) / settings_.input_scale_px;
    x_(2 * k) = d.x();
    x_(2 * k + 1) = d.y();
    if (settings_.velocity_inputs) {
      const Eigen::Vector2d v =
          (ibvs.feature_velocity_pxps[i] - ibvs.reference_velocity_pxps[i]) / settings_.velocity_scale_pxps;
      x_(2 * control::kNumCorners + 2 * k) = v.x();
      x_(2 * control::kNumCorners + 2 * k + 1) = v.y();
    }
  }
  const double e = ibvs.err_px;  // eq. (14), predicted corners vs s*
  if (!in_segment_) {
    learner_.begin_episode();
    ++segments_;
    prev_err_px_ = e;
  }
  const double de = e - prev_err_px_;
  prev_err_px_ = e;
  const bool give_up = e > settings_.fallback_err_px;
  const learning::FirlStepResult r =
      give_up ? learner_.step(x_, e, de, rng_, -1.0) : learner_.step(x_, e, de, rng_);
  in_segment_ = !give_up;
  LearningSample s;
  s.step = learner_.step_count();
  s.time_s = t_s;
  s.err_px = e;
  s.derr_px = de;
  s.reinforcement = r.reinforcement;
  s.sigma = r.sigma;
  s.max_abs_weight = learner_.drnn().weights().cwiseAbs().maxCoeff();
  samples_.push_back(s);
  if (r.status == learning::LearnerStatus::kDiverged) {
    cmd.kind = control::ServoCommand::Kind::kDiverged;
    cmd.reason = learner_.divergence_reason();
    return cmd;
  }
  if (give_up) {
    ++fallbacks_;
    cmd.kind = control::ServoCommand::Kind::kFallback;
    return cmd;
  }
  const auto y = learner_.outputs();
  for (int j = 0; j < control::kNumArmJoints; ++j)
    cmd.qdot_radps(j) = std::clamp(y(j), -1.0, 1.0) * settings_.output_speed_radps(j);
  return cmd;
}

}  // namespace vsgrasp::runs
