// Two fresh worlds given the same command sequence end bit-identical (docs/design.md §5).
#include <gtest/gtest.h>

#include <random>

#include "sim/world.h"

namespace vsgrasp::sim {
namespace {

struct Snapshot {
  Eigen::VectorXd q, qd;
  Eigen::Matrix4d cube;
  double opening;
};

Snapshot run(std::uint64_t seed, int steps) {
  WorldConfig cfg;
  cfg.tray.motion = TrayMotion::circle({0.45, 0.0}, 0.05, 0.3);
  World world(cfg);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int s = 0; s < steps; ++s) {
    if (s % 12 == 0) {  // a new velocity command every 50 ms, like a camera-rate controller
      Eigen::VectorXd qd(5);
      for (int i = 0; i < 5; ++i) qd[i] = 0.5 * u(rng);
      world.set_velocity_targets(qd);
    }
    if (s == steps / 2) world.close_gripper();
    world.step();
  }
  return {world.joint_positions(), world.joint_velocities(), world.cube_pose().matrix(),
          world.gripper_opening_m()};
}

TEST(Determinism, FreshWorldsAreBitIdentical) {
  const Snapshot a = run(7, 720), b = run(7, 720);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(a.q[i], b.q[i]);
    EXPECT_EQ(a.qd[i], b.qd[i]);
  }
  for (int i = 0; i < 16; ++i) EXPECT_EQ(a.cube.data()[i], b.cube.data()[i]);
  EXPECT_EQ(a.opening, b.opening);
  // and the comparison can fail: another command sequence ends elsewhere
  const Snapshot c = run(8, 720);
  EXPECT_NE(a.q, c.q);
}

}  // namespace
}  // namespace vsgrasp::sim
