// The command pattern both physics worlds of the benchmark follow: small sinusoids about the home pose
// of the RV-M2, the gripper toggling every 2 s, at the 240 Hz physics rate.
#pragma once

#include <cmath>

namespace vsgrasp::bench {

constexpr double kDt = 1.0 / 240.0;
inline constexpr double kHome[5] = {0.0, 0.785398163397, -1.570796326795, -0.785398163397, 0.0};

/// Position target of arm joint `joint` (0..4) at time t [rad].
inline double target(int joint, double t) {
  const double amp[5] = {0.2, 0.1, 0.1, 0.1, 0.2};
  return kHome[joint] + amp[joint] * std::sin(2 * M_PI * 0.25 * t + joint);
}
/// Its time derivative [rad/s].
inline double target_rate(int joint, double t) {
  const double amp[5] = {0.2, 0.1, 0.1, 0.1, 0.2};
  return amp[joint] * 2 * M_PI * 0.25 * std::cos(2 * M_PI * 0.25 * t + joint);
}
/// One finger's opening target at time t [m]: 0.03 (open) and 0 (closed) in turns of 2 s.
inline double finger_target(double t) { return (static_cast<int>(t / 2.0) % 2 == 0) ? 0.03 : 0.0; }

}  // namespace vsgrasp::bench
