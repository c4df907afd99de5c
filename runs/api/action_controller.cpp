#include "runs/api/action_controller.h"

#include <utility>

#include "runs/controllers/command_check.h"

namespace vsgrasp::runs {

std::string action_error(const Action& action, const control::ArmKinematics& arm) {
  return speed_command_error(action.qdot_radps, arm);
}

ActionController::ActionController(const Scenario& scenario, const control::ArmKinematics& arm, Source source)
    : arm_(arm),
      source_(std::move(source)),
      close_time_s_(scenario.grasp.close_time_s),
      lift_m_(scenario.grasp.lift_m) {}

ControlCommand ActionController::update(const control::ControllerInput& input) {
  const Action a = source_(input);
  if (const std::string bad = action_error(a, arm_); !bad.empty()) throw ControllerError("action: " + bad);
  const double t = input.joints.time_s;
  const double tcp_z = arm_.base_T_tcp(input.joints.q_rad).translation().z();
  if (phase_ == GraspPhase::kApproach && a.close_gripper) {
    phase_ = GraspPhase::kClose;
    closed_at_s_ = t;
  }
  if (phase_ == GraspPhase::kClose && t - closed_at_s_ >= close_time_s_ - 1e-9) {
    phase_ = GraspPhase::kLift;
    grasp_time_s_ = t;
    lift_from_z_m_ = tcp_z;
  }
  if (phase_ == GraspPhase::kLift && tcp_z - lift_from_z_m_ >= lift_m_) phase_ = GraspPhase::kHold;
  ControlCommand c;
  c.mode = ControlCommand::Mode::kVelocity;
  c.value = a.qdot_radps;
  c.close_gripper = phase_ != GraspPhase::kApproach;
  return c;
}

}  // namespace vsgrasp::runs
