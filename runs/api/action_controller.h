// A controller that is nothing but its actions: each camera frame some source (the stepping environment's
// caller, or a user's Python or C++ policy) gives the five joint speed targets and the gripper command,
// and this class keeps the grasp phases the judge needs from the gripper command and the arm's own joint
// readings:
//   approach  until the first frame whose action closes the gripper (it closes for good)
//   close     for the scenario's grasp.close_time_s (the jaws closing; the joint targets still apply)
//   lift      until the TCP, by forward kinematics of the joint readings, is grasp.lift_m above where
//             it was when the jaws had closed
//   hold      the judge watches grasp.hold_s and decides, as for every controller.
#pragma once

#include <functional>
#include <string>

#include "control/arm_kinematics.h"
#include "runs/controllers/episode_controller.h"
#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {

/// One frame's action: joint speed targets (rad/s, within Table 1) and whether to close the gripper.
struct Action {
  control::Vector5d qdot_radps = control::Vector5d::Zero();
  bool close_gripper = false;
};

/// Why `action` cannot be applied (a speed not finite or beyond Table 1), naming the joint, the value and
/// the allowed range; "" when it can.
std::string action_error(const Action& action, const control::ArmKinematics& arm);

class ActionController : public EpisodeController {
 public:
  /// `source` gives each frame's action from the frame's input; it may throw ControllerError.
  using Source = std::function<Action(const control::ControllerInput&)>;
  ActionController(const Scenario& scenario, const control::ArmKinematics& arm, Source source);

  /// Throws ControllerError naming the field when the source's action cannot be applied.
  ControlCommand update(const control::ControllerInput& input) override;
  GraspPhase phase() const override { return phase_; }
  double grasp_time_s() const override { return grasp_time_s_; }

 private:
  control::ArmKinematics arm_;
  Source source_;
  double close_time_s_, lift_m_;
  GraspPhase phase_ = GraspPhase::kApproach;
  double closed_at_s_ = -1, grasp_time_s_ = -1;
  double lift_from_z_m_ = 0;
};

}  // namespace vsgrasp::runs
