// A scripted top-down grasp with the physics settings of docs/design.md §5: close, lift 50 mm, hold 2 s.
// Judged from contacts as docs/design.md §10 does. Once on a still tray, once grasping while tracking
// the tray at 10 mm/s.
#include <gtest/gtest.h>

#include <functional>

#include "sim/test/rvm2_analytic.h"
#include "sim/world.h"

namespace vsgrasp::sim {
namespace {

constexpr double kLift = 0.050;

struct GraspResult {
  double rise_m = 0;
  double worst_tcp_offset_m = 0;  // cube centre vs TCP during the hold
  double normal_dot = 1;          // n_left . n_right at the end
  double force_left_n = 0, force_right_n = 0;
  int support_points = -1;
  double opening_m = 0;
  bool diverged = true;
};

// tray_xy(t): where the cube is expected (the tray's trajectory); the TCP follows it.
GraspResult scripted_grasp(const TrayMotion& motion, double finger_force_n = 15.0) {
  WorldConfig cfg;
  cfg.tray.motion = motion;
  cfg.gripper.force_n = finger_force_n;
  World world(cfg);
  // TCP at the cube's centre height: fingertips (10 mm below the TCP) 5 mm above the tray surface
  const double z_grasp = world.tray_top_z_m() + 0.5 * cfg.cube.size_m.z();
  auto tcp_goal = [&](double t, double lift) {
    const Eigen::Vector2d xy = motion.position_xy(t);
    return Eigen::Vector3d(xy.x(), xy.y(), z_grasp + lift);
  };
  auto command = [&](double lift) {
    Eigen::VectorXd q;
    EXPECT_TRUE(test::top_down_ik(tcp_goal(world.time_s() + world.dt_s(), lift), 0.0, q));
    world.set_position_targets(q);
  };
  Eigen::VectorXd q0;
  EXPECT_TRUE(test::top_down_ik(tcp_goal(0, 0), 0.0, q0));
  world.set_joint_positions(q0);
  EXPECT_NEAR((world.frame_pose("tcp").translation() - tcp_goal(0, 0)).norm(), 0, 1e-6);
  world.open_gripper();
  const double z0 = world.cube_pose().translation().z();

  auto run = [&](double seconds, const std::function<double(double)>& lift_of_s) {
    const int n = static_cast<int>(std::lround(seconds / world.dt_s()));
    for (int i = 0; i < n; ++i) {
      command(lift_of_s(static_cast<double>(i + 1) / n));
      world.step();
    }
  };
  run(0.25, [](double) { return 0.0; });  // settle while tracking
  world.close_gripper();
  run(0.5, [](double) { return 0.0; });                                    // squeeze
  run(1.0, [](double s) { return kLift * (3 * s * s - 2 * s * s * s); });  // lift (smoothstep)
  GraspResult r;
  const int hold = static_cast<int>(std::lround(2.0 / world.dt_s()));
  for (int i = 0; i < hold; ++i) {
    command(kLift);
    world.step();
    const double d = (world.cube_pose().translation() - world.frame_pose("tcp").translation()).norm();
    r.worst_tcp_offset_m = std::max(r.worst_tcp_offset_m, d);
  }
  const ContactSummary left = summarize(world.cube_finger_contacts(Finger::kLeft));
  const ContactSummary right = summarize(world.cube_finger_contacts(Finger::kRight));
  r.rise_m = world.cube_pose().translation().z() - z0;
  r.normal_dot = left.normal_on_b.dot(right.normal_on_b);
  r.force_left_n = left.normal_force_n;
  r.force_right_n = right.normal_force_n;
  r.support_points = summarize(world.cube_support_contacts()).points;
  r.opening_m = world.gripper_opening_m();
  r.diverged = world.diverged();
  return r;
}

void expect_held(const GraspResult& r, const CubeConfig& cube) {
  EXPECT_FALSE(r.diverged);
  EXPECT_GT(r.force_left_n, 1.0);
  EXPECT_GT(r.force_right_n, 1.0);
  EXPECT_LT(r.normal_dot, -0.9);
  EXPECT_EQ(r.support_points, 0);
  EXPECT_GE(r.rise_m, 0.045);
  EXPECT_LT(r.worst_tcp_offset_m, 0.005);
  EXPECT_NEAR(r.opening_m, cube.size_m.y(), 0.002);  // the jaws rest on the cube's faces
  std::cout << "rise " << r.rise_m * 1000 << " mm, worst cube-TCP " << r.worst_tcp_offset_m * 1000
            << " mm, n_L.n_R " << r.normal_dot << ", forces " << r.force_left_n << " / " << r.force_right_n
            << " N, opening " << r.opening_m * 1000 << " mm\n";
}

TEST(Grasp, TopDownGraspLiftAndHoldOnStillTray) {
  const GraspResult r = scripted_grasp(TrayMotion::stationary({0.49, 0.0}));
  expect_held(r, CubeConfig{});
}

TEST(Grasp, GraspWhileTrackingTrayAt10mmPerSecond) {
  const GraspResult r = scripted_grasp(TrayMotion::line({0.49, -0.03}, {0, 1}, 0.010));
  expect_held(r, CubeConfig{});
}

// the gear constraint keeps the jaws symmetric about the hand axis: closing on a cube 4 mm off-centre
// pushes it onto the axis instead of letting one jaw give way
TEST(Grasp, GearKeepsJawsSymmetric) {
  WorldConfig cfg;
  cfg.tray.motion = TrayMotion::stationary({0.49, 0.004});
  World world(cfg);
  Eigen::VectorXd q;
  ASSERT_TRUE(test::top_down_ik({0.49, 0.0, world.tray_top_z_m() + 0.015}, 0.0, q));
  world.set_joint_positions(q);
  world.close_gripper();
  for (int i = 0; i < 180; ++i) {
    world.set_position_targets(q);
    world.step();
  }
  const Eigen::Isometry3d tcp = world.frame_pose("tcp");
  const Eigen::Vector3d l = tcp.inverse() * world.frame_pose("finger_left_link").translation();
  const Eigen::Vector3d r = tcp.inverse() * world.frame_pose("finger_right_link").translation();
  EXPECT_NEAR(l.y() + r.y(), 0.0, 2e-4);  // q_left == q_right
  EXPECT_NEAR(l.y() - r.y(), 0.050, 2e-3);
  EXPECT_NEAR(world.cube_pose().translation().y(), tcp.translation().y(), 1e-3);
}

// negative control: with 0.3 N per finger (friction 2 x 0.3 N < weight 0.98 N) the same script drops it
TEST(Grasp, TooWeakGripperDropsTheCube) {
  const GraspResult r = scripted_grasp(TrayMotion::stationary({0.49, 0.0}), 0.3);
  EXPECT_FALSE(r.diverged);
  EXPECT_LT(r.rise_m, 0.045);
}

}  // namespace
}  // namespace vsgrasp::sim
