#include "runs/controllers/command_check.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vsgrasp::runs {

std::optional<std::string> command_error(const ControlCommand& command, const control::ArmKinematics& arm) {
  const bool velocity = command.mode == ControlCommand::Mode::kVelocity;
  const control::Vector5d lo = velocity ? control::Vector5d(-arm.max_speed_radps()) : arm.lower_rad();
  const control::Vector5d hi = velocity ? arm.max_speed_radps() : arm.upper_rad();
  for (int j = 0; j < control::kNumArmJoints; ++j) {
    const double v = command.value(j);
    // a command scaled to the limit lands on either side of it by rounding: that is within it
    const double slack = 1e-9 * std::max(std::abs(lo(j)), std::abs(hi(j)));
    if (std::isfinite(v) && v >= lo(j) - slack && v <= hi(j) + slack) continue;
    std::ostringstream m;
    m.precision(6);
    m << (velocity ? "joint speed target" : "joint position target") << " " << j + 1 << " ("
      << control::ArmKinematics::kJointNames[j] << ") = " << v << (velocity ? " rad/s" : " rad")
      << (std::isfinite(v) ? " is outside " : " is not finite; allowed: ") << "[" << lo(j) << ", " << hi(j)
      << "]" << (velocity ? " rad/s (Table 1)" : " rad (the joint's range)");
    return m.str();
  }
  return std::nullopt;
}

std::string speed_command_error(const control::Vector5d& qdot_radps, const control::ArmKinematics& arm) {
  ControlCommand c;
  c.mode = ControlCommand::Mode::kVelocity;
  c.value = qdot_radps;
  return command_error(c, arm).value_or("");
}

}  // namespace vsgrasp::runs
