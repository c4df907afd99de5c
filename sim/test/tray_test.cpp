// The kinematic tray carries the cube by friction.
#include <gtest/gtest.h>

#include "sim/tray_motion.h"
#include "sim/world.h"

namespace vsgrasp::sim {
namespace {

// velocity_xy is the time derivative of position_xy, for each kind (central differences)
TEST(TrayMotion, VelocityIsDerivativeOfPosition) {
  const TrayMotion kinds[] = {
      TrayMotion::line({0.4, -0.1}, {1, 2}, 0.01),
      TrayMotion::constant_acceleration({0.4, 0}, {0.01, -0.02}, {0.003, 0.001}),
      TrayMotion::circle({0.45, 0}, 0.05, 0.3, 0.7),
      TrayMotion::stationary({0.45, 0.01}),
      TrayMotion::shuttle({0.45, 0}, {0, 1}, 0.01, 0.02, 0.03),
  };
  for (const TrayMotion& m : kinds) {
    for (double t : {0.0, 1.3, 7.9}) {
      const double h = 1e-5;
      const Eigen::Vector2d fd = (m.position_xy(t + h) - m.position_xy(t - h)) / (2 * h);
      EXPECT_NEAR((fd - m.velocity_xy(t)).norm(), 0, 1e-8);
    }
  }
  EXPECT_NEAR(TrayMotion::line({0, 0}, {3, 4}, 0.01).velocity_xy(2).norm(), 0.01, 1e-15);
  EXPECT_THROW(TrayMotion::line({0, 0}, {0, 0}, 0.01), std::invalid_argument);
  EXPECT_THROW(TrayMotion::circle({0, 0}, 0, 1), std::invalid_argument);
}

// A shuttle runs forward to its far end, reverses, runs to its back end, and so on, at constant speed.
TEST(TrayMotion, ShuttleReversesAtBothEndsAndStaysInItsStroke) {
  const TrayMotion m = TrayMotion::shuttle({0.45, 0.1}, {3, 4}, 0.02, 0.01, 0.05);
  const Eigen::Vector2d d(0.6, 0.8);
  double lo = 0, hi = 0;
  for (double t = 0; t < 30; t += 0.01) {
    const double s = (m.position_xy(t) - Eigen::Vector2d(0.45, 0.1)).dot(d);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
    EXPECT_NEAR(m.velocity_xy(t).norm(), 0.02, 1e-15);
  }
  EXPECT_NEAR(lo, -0.01, 1e-3);
  EXPECT_NEAR(hi, 0.05, 1e-3);
  EXPECT_GT(m.velocity_xy(1.0).dot(d), 0) << "starts forward";
  EXPECT_LT(m.velocity_xy(3.5).dot(d), 0) << "reversed after 0.05 m";
  EXPECT_NEAR((m.position_xy(2.5) - Eigen::Vector2d(0.45, 0.1)).dot(d), 0.05, 1e-12)
      << "the far end at 2.5 s";
  EXPECT_THROW(TrayMotion::shuttle({0, 0}, {1, 0}, 0.01, 0, 0), std::invalid_argument);
  EXPECT_THROW(TrayMotion::shuttle({0, 0}, {1, 0}, 0.01, -0.01, 0.02), std::invalid_argument);
}

TEST(Tray, CarriesCubeAt10mmPerSecondFor10s) {
  WorldConfig cfg;  // default: straight line along +y at 0.010 m/s (the paper's object speed)
  World world(cfg);
  const Eigen::Vector3d p0 = world.cube_pose().translation();
  const double rest_z = world.tray_top_z_m() + 0.5 * cfg.cube.size_m.z();
  double worst_offset = 0;  // cube vs tray centre, should stay at the initial offset (0)
  for (int s = 0; s < 2400; ++s) {
    world.step();
    const Eigen::Vector3d d = world.cube_pose().translation() - world.tray_pose().translation();
    worst_offset = std::max(worst_offset, d.head<2>().norm());
    ASSERT_TRUE(world.cube_awake()) << "cube fell asleep at step " << s;
  }
  ASSERT_FALSE(world.diverged());
  EXPECT_NEAR(world.time_s(), 10.0, 1e-9);
  const Eigen::Vector3d p1 = world.cube_pose().translation();
  const double mean_speed = (p1 - p0).head<2>().norm() / world.time_s();
  EXPECT_NEAR(mean_speed, 0.010, 0.010 * 0.02);
  EXPECT_NEAR((p1 - p0).normalized().dot(Eigen::Vector3d::UnitY()), 1.0, 1e-3);
  // still moving with the tray at the end, resting on it, not sliding on it
  EXPECT_NEAR(world.cube_linear_velocity().y(), 0.010, 0.010 * 0.02);
  EXPECT_NEAR(p1.z(), rest_z, 1e-3);
  EXPECT_LT(worst_offset, 1e-3);
  const ContactSummary on_tray = summarize(world.contacts_between(kCubeName, kTrayName));
  EXPECT_GE(on_tray.points, 3);
  EXPECT_NEAR(on_tray.normal_force_n, cfg.cube.mass_kg * 9.81, 0.05);
  EXPECT_GT(on_tray.normal_on_b.z(), 0.99);  // tray pushes the cube up
  std::cout << "cube mean speed " << mean_speed * 1000 << " mm/s, worst slip " << worst_offset * 1000
            << " mm, support force " << on_tray.normal_force_n << " N\n";
}

TEST(Tray, CircleAndAccelerationKeepTheCubeOnTheTray) {
  for (const TrayMotion& m : {TrayMotion::circle({0.45, 0.0}, 0.06, 0.25),
                              TrayMotion::constant_acceleration({0.45, -0.08}, {0, 0.005}, {0, 0.002})}) {
    WorldConfig cfg;
    cfg.tray.motion = m;
    cfg.cube.offset_on_tray_xy_m = Eigen::Vector2d(0.03, -0.02);
    cfg.cube.yaw_rad = 0.4;
    World world(cfg);
    world.step(1200);
    ASSERT_FALSE(world.diverged());
    const Eigen::Vector3d d = world.cube_pose().translation() - world.tray_pose().translation();
    EXPECT_NEAR((d.head<2>() - cfg.cube.offset_on_tray_xy_m).norm(), 0, 1e-3);
    const Eigen::Vector2d tray_v = m.velocity_xy(world.time_s());
    EXPECT_NEAR((world.cube_linear_velocity().head<2>() - tray_v).norm(), 0, 0.02 * tray_v.norm() + 1e-4);
    // the tray translates only: the cube keeps its yaw
    const Eigen::Vector3d x = world.cube_pose().linear().col(0);
    EXPECT_NEAR(std::atan2(x.y(), x.x()), 0.4, 1e-2);
  }
}

}  // namespace
}  // namespace vsgrasp::sim
