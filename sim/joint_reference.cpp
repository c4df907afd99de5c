#include "sim/joint_reference.h"

#include <algorithm>

namespace vsgrasp::sim {

void JointReference::reset(double q) {
  mode_ = Mode::kPosition;
  target_ = q;
  q_ref_ = q;
  qd_ref_ = 0;
  interval_steps_ = 1;
  steps_done_ = 0;
}

void JointReference::command_position(double q_target, int interval_steps) {
  mode_ = Mode::kPosition;
  target_ = q_target;
  interval_steps_ = std::max(1, interval_steps);
  steps_done_ = 0;
}

void JointReference::command_velocity(double qd) {
  mode_ = Mode::kVelocity;
  target_ = qd;
}

void JointReference::advance(const JointLimits& lim, double q, double dt, double taper_per_s, double windup) {
  const double vmax = lim.max_speed;
  double v = 0;
  if (mode_ == Mode::kPosition) {
    const double goal = lim.limited ? std::clamp(target_, lim.lower, lim.upper) : target_;
    // linear interpolation toward the target over what is left of its interval
    const int left = std::max(1, interval_steps_ - steps_done_);
    if (steps_done_ < interval_steps_) ++steps_done_;
    v = std::clamp((goal - q_ref_) / (left * dt), -vmax, vmax);
  } else {
    v = std::clamp(target_, -vmax, vmax);
    if (lim.limited) {
      // taper toward the limit ahead: |v| <= taper * distance
      if (v > 0) v = std::min(v, taper_per_s * std::max(0.0, lim.upper - q_ref_));
      if (v < 0) v = std::max(v, -taper_per_s * std::max(0.0, q_ref_ - lim.lower));
    }
  }
  double next = q_ref_ + v * dt;
  if (lim.limited) next = std::clamp(next, lim.lower, lim.upper);
  next = std::clamp(next, q - windup, q + windup);
  qd_ref_ = v;
  q_ref_ = next;
}

}  // namespace vsgrasp::sim
