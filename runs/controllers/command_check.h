// The check a user's command passes before the episode applies it: finite values within the arm's joint
// ranges (position targets) or within Table 1's joint speeds (velocity targets), up to a relative 1e-9 (a
// command scaled onto the limit lands on either side of it by rounding).
#pragma once

#include <optional>
#include <string>

#include "control/arm_kinematics.h"
#include "runs/controllers/episode_controller.h"

namespace vsgrasp::runs {

/// Why `command` cannot be applied, naming the joint, the value and the allowed range; nullopt when it can.
std::optional<std::string> command_error(const ControlCommand& command, const control::ArmKinematics& arm);
/// The same for joint speed targets alone; "" when they can be applied.
std::string speed_command_error(const control::Vector5d& qdot_radps, const control::ArmKinematics& arm);

}  // namespace vsgrasp::runs
