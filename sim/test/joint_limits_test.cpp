// Commands beyond the limits: no joint exceeds its Table 1 speed by more than 2 % nor its range by more
// than 0.5 deg.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "sim/joint_reference.h"
#include "sim/test/rvm2_analytic.h"
#include "sim/world.h"

namespace vsgrasp::sim {
namespace {

TEST(JointReference, PositionModeIsRateLimitedAndClamped) {
  const JointLimits lim{-1.0, 1.0, true, 2.0};
  JointReference r;
  r.reset(0.0);
  r.command_position(5.0);  // beyond the range
  const double dt = 0.01;
  double prev = r.q_ref();
  for (int i = 0; i < 200; ++i) {
    r.advance(lim, r.q_ref(), dt, 20.0, 1.0);
    EXPECT_LE(std::abs(r.q_ref() - prev), 2.0 * dt + 1e-15);
    EXPECT_LE(r.q_ref(), 1.0);
    prev = r.q_ref();
  }
  EXPECT_DOUBLE_EQ(r.q_ref(), 1.0);
  EXPECT_DOUBLE_EQ(r.qd_ref(), 0.0);
}

// a target sent with an interval of n steps is reached after n steps at constant speed (a stream of
// targets, one per camera frame, becomes a constant-speed motion instead of one jump per target)
TEST(JointReference, PositionTargetIsInterpolatedOverItsInterval) {
  const JointLimits lim{-1.0, 1.0, true, 2.0};
  const double dt = 0.01;
  JointReference r;
  r.reset(0.0);
  for (int frame = 1; frame <= 3; ++frame) {
    r.command_position(0.05 * frame, 5);  // a ramp at 1 rad/s, a target every 5 steps
    for (int i = 0; i < 5; ++i) {
      r.advance(lim, r.q_ref(), dt, 20.0, 1.0);
      EXPECT_NEAR(r.qd_ref(), 1.0, 1e-12);
    }
    EXPECT_NEAR(r.q_ref(), 0.05 * frame, 1e-12);
  }
  // past its interval the reference holds the target; an interval of 1 reaches it in one step
  r.advance(lim, r.q_ref(), dt, 20.0, 1.0);
  EXPECT_NEAR(r.qd_ref(), 0.0, 1e-12);
  r.command_position(0.16, 1);
  r.advance(lim, r.q_ref(), dt, 20.0, 1.0);
  EXPECT_NEAR(r.q_ref(), 0.16, 1e-12);
  // the speed limit still holds: 0.5 rad in 5 steps would be 10 rad/s
  r.command_position(0.66, 5);
  r.advance(lim, r.q_ref(), dt, 20.0, 1.0);
  EXPECT_NEAR(r.qd_ref(), 2.0, 1e-12);
}

TEST(JointReference, VelocityModeTapersToZeroAtTheLimit) {
  const JointLimits lim{-1.0, 1.0, true, 2.0};
  JointReference r;
  r.reset(0.9);
  r.command_velocity(100.0);
  r.advance(lim, 0.9, 0.01, 20.0, 1.0);
  EXPECT_NEAR(r.qd_ref(), 20.0 * 0.1, 1e-12);  // tapered: 20/s * 0.1 rad, below the 2 rad/s limit
  for (int i = 0; i < 1000; ++i) r.advance(lim, r.q_ref(), 0.01, 20.0, 1.0);
  EXPECT_LE(r.q_ref(), 1.0);
  EXPECT_LT(r.qd_ref(), 1e-6);
  // and away from the limit the full (clamped) speed is allowed
  r.command_velocity(-100.0);
  r.advance(lim, r.q_ref(), 0.01, 20.0, 1.0);
  EXPECT_DOUBLE_EQ(r.qd_ref(), -2.0);
}

TEST(JointLimits, CommandsBeyondLimitsNeverExceedTable1) {
  WorldConfig cfg;
  World world(cfg);
  const auto& lim = world.arm_limits();
  Eigen::VectorXd worst_speed_ratio = Eigen::VectorXd::Zero(5);
  Eigen::VectorXd worst_excess = Eigen::VectorXd::Constant(5, -1e9);  // rad beyond the range
  Eigen::VectorXd reached_hi = Eigen::VectorXd::Constant(5, -1e9),
                  reached_lo = Eigen::VectorXd::Constant(5, 1e9);
  auto run = [&](double seconds) {
    const int n = static_cast<int>(seconds / world.dt_s());
    for (int s = 0; s < n; ++s) {
      world.step();
      const Eigen::VectorXd q = world.joint_positions(), v = world.joint_velocities();
      for (int i = 0; i < 5; ++i) {
        const auto& l = lim[static_cast<size_t>(i)];
        worst_speed_ratio[i] = std::max(worst_speed_ratio[i], std::abs(v[i]) / l.max_speed);
        worst_excess[i] = std::max({worst_excess[i], q[i] - l.upper, l.lower - q[i]});
        reached_hi[i] = std::max(reached_hi[i], q[i]);
        reached_lo[i] = std::min(reached_lo[i], q[i]);
      }
    }
  };
  world.set_position_targets(Eigen::VectorXd::Constant(5, 10.0));  // far above every upper limit
  run(2.5);
  world.set_velocity_targets(Eigen::VectorXd::Constant(5, -100.0));  // huge, toward the lower limits
  run(3.0);
  world.set_velocity_targets(Eigen::VectorXd::Constant(5, 100.0));
  run(3.0);
  world.set_position_targets(Eigen::VectorXd::Constant(5, -10.0));
  run(3.0);
  ASSERT_FALSE(world.diverged());
  for (int i = 0; i < 5; ++i) {
    SCOPED_TRACE(world.arm_joint_names()[static_cast<size_t>(i)]);
    const auto& l = lim[static_cast<size_t>(i)];
    EXPECT_LE(worst_speed_ratio[i], 1.02);
    EXPECT_GT(worst_speed_ratio[i], 0.95);  // the commands did drive it at (nearly) full speed
    EXPECT_LE(worst_excess[i], test::deg(0.5));
    // it did travel (close to) the whole range
    EXPECT_GT(reached_hi[i], l.upper - test::deg(1.0));
    EXPECT_LT(reached_lo[i], l.lower + test::deg(1.0));
  }
  std::cout << "worst speed / limit: " << worst_speed_ratio.transpose()
            << "\nworst range excess [deg]: " << (worst_excess * 180 / M_PI).transpose() << "\n";
}

// Random speed targets within Table 1, a new one per 5 steps (the camera frame), as a random policy sends
// them: joints reverse at full speed together and the fingers hit the table and tray. The motors alone
// (bounded by their effort) let joints be dragged to 1.6-5x their speed here; the speed stops hold them.
TEST(JointLimits, RandomSpeedTargetsStayWithinTable1) {
  World world;
  const auto& lim = world.arm_limits();
  std::mt19937_64 rng(5);
  Eigen::VectorXd worst = Eigen::VectorXd::Zero(5);  // |qd| / Table 1
  for (int frame = 0; frame < 3000; ++frame) {
    Eigen::VectorXd qd(5);
    for (int i = 0; i < 5; ++i) {
      const double v = lim[static_cast<size_t>(i)].max_speed;
      qd[i] = std::uniform_real_distribution<double>(-v, v)(rng);
    }
    world.set_velocity_targets(qd);
    for (int s = 0; s < 5; ++s) {
      world.step();
      const Eigen::VectorXd v = world.joint_velocities();
      for (int i = 0; i < 5; ++i)
        worst[i] = std::max(worst[i], std::abs(v[i]) / lim[static_cast<size_t>(i)].max_speed);
    }
  }
  ASSERT_FALSE(world.diverged());
  for (int i = 0; i < 5; ++i) {
    SCOPED_TRACE(world.arm_joint_names()[static_cast<size_t>(i)]);
    EXPECT_LE(worst[i], 1 + kSpeedStopMargin + 1e-12);
  }
  std::cout << "random speed targets, worst speed / limit: " << worst.transpose() << "\n";
}

TEST(JointLimits, SizeChecked) {
  World world;
  EXPECT_THROW(world.set_position_targets(Eigen::VectorXd::Zero(4)), std::invalid_argument);
  EXPECT_THROW(world.set_velocity_targets(Eigen::VectorXd::Zero(6)), std::invalid_argument);
  EXPECT_THROW(world.set_joint_positions(Eigen::VectorXd::Zero(0)), std::invalid_argument);
}

}  // namespace
}  // namespace vsgrasp::sim
