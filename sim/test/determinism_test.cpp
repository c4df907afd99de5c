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

// position: targets about the home pose every 5 steps (the episode runner's pattern, interpolated over
// the interval by the world); else velocity commands every 12 steps
Snapshot run(std::uint64_t seed, int steps, bool position = false) {
  WorldConfig cfg;
  cfg.tray.motion = TrayMotion::circle({0.45, 0.0}, 0.05, 0.3);
  World world(cfg);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int s = 0; s < steps; ++s) {
    if (position && s % 5 == 0) {
      Eigen::VectorXd q(5);
      q << 0.0, 0.785398163397, -1.570796326795, -0.785398163397, 0.0;
      for (int i = 0; i < 5; ++i) q[i] += 0.2 * u(rng);
      world.set_position_targets(q);
    } else if (!position &&
               s % 12 == 0) {  // a new velocity command every 50 ms, like a camera-rate controller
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

TEST(Determinism, FreshWorldsAreBitIdenticalUnderPositionTargets) {
  const Snapshot a = run(7, 720, true), b = run(7, 720, true);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(a.q[i], b.q[i]);
    EXPECT_EQ(a.qd[i], b.qd[i]);
  }
  for (int i = 0; i < 16; ++i) EXPECT_EQ(a.cube.data()[i], b.cube.data()[i]);
  EXPECT_EQ(a.opening, b.opening);
  EXPECT_NE(a.q, run(8, 720, true).q);
}

}  // namespace
}  // namespace vsgrasp::sim
