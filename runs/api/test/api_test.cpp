// The public interface's own logic: registering a user's controller, the command check, the action
// controller's phases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "runs/api/action_controller.h"
#include "runs/api/user_controllers.h"
#include "runs/controllers/command_check.h"
#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace {

ControllerFactory still_factory() {
  return [](const ControllerContext& c) -> std::unique_ptr<EpisodeController> {
    return std::make_unique<ActionController>(c.scenario, c.arm,
                                              [](const control::ControllerInput&) { return Action{}; });
  };
}

TEST(UserControllers, ARegisteredControllerIsAKindWithItsVersion) {
  register_controller({"test_user_kind", "2.1", "a test"}, still_factory());
  const ControllerKind& k = controller_kind("test_user_kind");
  EXPECT_EQ(k.version, "2.1");
  EXPECT_TRUE(k.user_supplied);
  EXPECT_EQ(controller_names().back(), "test_user_kind");                    // after the shipped kinds
  register_controller({"test_user_kind", "2.2", "again"}, still_factory());  // replaces it
  EXPECT_EQ(controller_kind("test_user_kind").version, "2.2");
  const std::vector<std::string> names = controller_names();
  EXPECT_EQ(std::count(names.begin(), names.end(), "test_user_kind"), 1);
}

TEST(UserControllers, ShippedOrMalformedNamesAndEmptyVersionsAreRefused) {
  EXPECT_THROW(register_controller({"ibvs", "1", ""}, still_factory()), ScenarioError);
  EXPECT_THROW(register_controller({"My Servo", "1", ""}, still_factory()), ScenarioError);
  EXPECT_THROW(register_controller({"-x", "1", ""}, still_factory()), ScenarioError);
  EXPECT_THROW(register_controller({"fine_name", "", ""}, still_factory()), ScenarioError);
  EXPECT_FALSE(controller_kind("ibvs").user_supplied);
}

TEST(CommandCheck, NamesTheJointTheValueAndTheRange) {
  const control::ArmKinematics arm = control::ArmKinematics::rvm2();
  ControlCommand c;
  c.mode = ControlCommand::Mode::kVelocity;
  EXPECT_FALSE(command_error(c, arm));
  c.value(2) = 10.0;
  const auto bad = command_error(c, arm);
  ASSERT_TRUE(bad);
  EXPECT_NE(bad->find("joint speed target 3 (joint3_elbow) = 10 rad/s is outside"), std::string::npos)
      << *bad;
  c.value(2) = -arm.max_speed_radps()(2) * (1 + 1e-15);  // scaled onto the limit: rounding is within
  EXPECT_FALSE(command_error(c, arm));
  c.value(2) = std::nan("");
  EXPECT_NE(command_error(c, arm)->find("not finite"), std::string::npos);
  c = ControlCommand{};  // position targets: the joint's range
  c.value = arm.lower_rad();
  EXPECT_FALSE(command_error(c, arm));
  c.value(0) -= 0.1;
  EXPECT_NE(command_error(c, arm)->find("joint position target 1 (joint1_waist)"), std::string::npos);
}

TEST(ActionController, PhasesFollowTheGripperAndTheLift) {
  Scenario s;
  s.grasp.close_time_s = 0.5;
  s.grasp.lift_m = 0.05;
  const control::ArmKinematics arm = control::ArmKinematics::rvm2();
  Action next;
  ActionController c(s, arm, [&](const control::ControllerInput&) { return next; });
  control::ControllerInput in;
  in.joints.q_rad << 0.0, 0.6, -1.4, -0.8, 0.0;
  const double z0 = arm.base_T_tcp(in.joints.q_rad).translation().z();
  EXPECT_FALSE(c.update(in).close_gripper);
  EXPECT_EQ(c.phase(), GraspPhase::kApproach);
  next.close_gripper = true;
  in.joints.time_s = 1.0;
  EXPECT_TRUE(c.update(in).close_gripper);
  EXPECT_EQ(c.phase(), GraspPhase::kClose);
  next.close_gripper = false;  // the gripper stays closed
  in.joints.time_s = 1.5;
  EXPECT_TRUE(c.update(in).close_gripper);
  EXPECT_EQ(c.phase(), GraspPhase::kLift);
  EXPECT_DOUBLE_EQ(c.grasp_time_s(), 1.5);
  // raise the TCP by the shoulder until it is lift_m higher
  for (int i = 0; i < 400 && c.phase() == GraspPhase::kLift; ++i) {
    in.joints.q_rad(1) += 0.002;
    in.joints.time_s += 0.02;
    c.update(in);
  }
  EXPECT_EQ(c.phase(), GraspPhase::kHold);
  EXPECT_GE(arm.base_T_tcp(in.joints.q_rad).translation().z() - z0, 0.05);
  next.qdot_radps(0) = 100.0;
  EXPECT_THROW(c.update(in), ControllerError);
}

}  // namespace
}  // namespace vsgrasp::runs
