// The multibody built from the URDF against an independent analytic FK (Movemaster formula).
#include <gtest/gtest.h>

#include <random>

#include "sim/test/rvm2_analytic.h"
#include "sim/world.h"

namespace vsgrasp::sim {
namespace {

double rotation_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(Kinematics, TcpMatchesAnalyticFkOver100RandomConfigurations) {
  World world;
  std::mt19937_64 rng(20240601);
  const auto& lim = world.arm_limits();
  double worst_p = 0, worst_r = 0;
  for (int n = 0; n < 100; ++n) {
    Eigen::VectorXd q(5);
    for (int i = 0; i < 5; ++i) {
      q[i] = std::uniform_real_distribution<double>(lim[static_cast<size_t>(i)].lower,
                                                    lim[static_cast<size_t>(i)].upper)(rng);
    }
    world.set_joint_positions(q);
    ASSERT_TRUE(world.joint_positions().isApprox(q, 1e-12));
    const Eigen::Isometry3d bullet = world.frame_pose("tcp");
    const Eigen::Isometry3d analytic = test::analytic_tcp(q);
    worst_p = std::max(worst_p, (bullet.translation() - analytic.translation()).norm());
    worst_r = std::max(worst_r, rotation_error(bullet.linear(), analytic.linear()));
  }
  EXPECT_LT(worst_p, 1e-6);
  EXPECT_LT(worst_r, 1e-6);
}

TEST(Kinematics, ZeroPoseAndCameraFrame) {
  World world;
  world.set_joint_positions(Eigen::VectorXd::Zero(5));
  // zero pose: everything horizontal along +x, TCP at a1 + a2 + a3 + 0.24, height d1
  const Eigen::Isometry3d tcp = world.frame_pose("tcp");
  EXPECT_NEAR((tcp.translation() - Eigen::Vector3d(0.12 + 0.25 + 0.2 + 0.24, 0, 0.4)).norm(), 0, 1e-9);
  // camera optical frame: 0.10 m along the approach axis, 0.07 m off it along hand z, optical axis tilted
  // 35 deg from the approach axis toward it; image x along the jaw direction (hand y)
  const Eigen::Isometry3d cam = world.frame_pose("camera_optical");
  const double tilt = 35.0 * M_PI / 180.0;
  EXPECT_NEAR((cam.linear().col(2) - Eigen::Vector3d(std::cos(tilt), 0, -std::sin(tilt))).norm(), 0, 1e-9);
  EXPECT_NEAR((cam.linear().col(0) - Eigen::Vector3d::UnitY()).norm(), 0, 1e-9);
  EXPECT_NEAR((cam.translation() - Eigen::Vector3d(0.12 + 0.25 + 0.2 + 0.07 + 0.10, 0, 0.47)).norm(), 0,
              1e-9);
  EXPECT_THROW(world.frame_pose("no_such_frame"), std::invalid_argument);
}

TEST(Kinematics, GripperOpeningIsInnerFaceDistance) {
  World world;
  for (double opening : {0.0, 0.02, 0.05, 0.06}) {
    world.set_gripper_opening(opening);
    EXPECT_NEAR(world.gripper_opening_m(), opening, 1e-12);
    // each finger link frame lies on its inner face (URDF: box from 0 to 10 mm outward)
    const Eigen::Vector3d l = world.frame_pose("finger_left_link").translation();
    const Eigen::Vector3d r = world.frame_pose("finger_right_link").translation();
    EXPECT_NEAR((l - r).norm(), opening, 1e-9);
  }
}

TEST(Kinematics, VisualSceneHasEveryVisualAndTheScene) {
  World world;
  const render::Scene s = world.visual_scene();
  int robot = 0, cube_tops = 0;
  for (const auto& p : s.primitives) {
    if (p.name == "cube") cube_tops += p.has_top_rgb ? 1 : 0;
    if (p.name != "cube" && p.name != "tray" && p.name != "table") ++robot;
    if (p.name == "hand_link") {
      // the hand box sits 0.06 m along the hand axis from the flange
      const Eigen::Isometry3d flange = world.frame_pose("hand_link");
      EXPECT_NEAR((p.world_T_shape.translation() - flange * Eigen::Vector3d(0.06, 0, 0)).norm(), 0, 1e-12);
    }
  }
  EXPECT_EQ(robot, 8);  // the 8 URDF <visual>s; frames have none
  EXPECT_EQ(cube_tops, 1);
}

}  // namespace
}  // namespace vsgrasp::sim
