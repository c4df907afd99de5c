#include "runs/scenario/episode_setup.h"

#include <gtest/gtest.h>

#include <cmath>

#include "runs/scenario/scenario_error.h"
#include "runs/scenario/seeding.h"

namespace vsgrasp::runs {

TEST(EpisodeSetup, SameSeedSameDrawAndPathStaysInReach) {
  Scenario s = default_scenario();
  s.motion.speed_mps = {0.05, 0.05};
  s.workspace.path_check_s = 8;
  for (std::uint64_t i = 0; i < 50; ++i) {
    const auto a = draw_episode_setup(s, episode_seed(1, i));
    const auto b = draw_episode_setup(s, episode_seed(1, i));
    EXPECT_EQ(a.cube_start_xy, b.cube_start_xy);
    EXPECT_EQ(a.heading_rad, b.heading_rad);
    for (double t = 0; t <= s.workspace.path_check_s; t += 0.5) {
      const double r = path_position(a, s.motion.type, t).norm();
      EXPECT_GE(r, s.workspace.reach_radius_m.min - 1e-3);
      EXPECT_LE(r, s.workspace.reach_radius_m.max + 1e-3);
    }
  }
}

// workspace.boundary shuttle: every heading is kept on the first draw, and the tray reverses where the
// line leaves the reach band, so the cube stays in reach for any time at any speed.
TEST(EpisodeSetup, ShuttleKeepsEveryHeadingAndStaysInReach) {
  Scenario s = default_scenario();
  s.motion.speed_mps = {0.1, 0.1};
  s.workspace.boundary = "shuttle";
  int quadrant_counts[4] = {0, 0, 0, 0};
  for (std::uint64_t i = 0; i < 80; ++i) {
    const auto a = draw_episode_setup(s, episode_seed(2, i));
    ASSERT_TRUE(a.shuttle);
    EXPECT_GE(a.shuttle_back_m + a.shuttle_forward_m, 0.02);
    EXPECT_LE(a.draws, 2) << "a heading was redrawn";
    const double deg = std::fmod(a.heading_rad * 180 / M_PI + 360.0, 360.0);
    ++quadrant_counts[static_cast<int>(deg / 90) % 4];
    for (double t = 0; t <= 60; t += 0.05) {
      const Eigen::Vector2d p = path_position(a, s.motion.type, t);
      EXPECT_GE(p.norm(), s.workspace.reach_radius_m.min - 1e-6);
      EXPECT_LE(p.norm(), s.workspace.reach_radius_m.max + 1e-6);
      EXPECT_LE(std::abs(std::atan2(p.y(), p.x())) * 180 / M_PI, s.workspace.reach_azimuth_deg + 1e-4);
    }
  }
  for (int q = 0; q < 4; ++q) EXPECT_GE(quadrant_counts[q], 10) << "headings in quadrant " << q;
  s.motion.type = MotionType::kCircle;
  EXPECT_THROW(validate(s), ScenarioError) << "shuttle applies to line motion only";
}

TEST(EpisodeSetup, PathsMoveAtTheGivenSpeed) {
  EpisodeSetup s;
  s.cube_start_xy = {0.45, 0.0};
  s.heading_rad = 0.3;
  s.speed_mps = 0.01;
  s.circle_radius_m = 0.06;
  for (MotionType type : {MotionType::kLine, MotionType::kCircle}) {
    const double step = (path_position(s, type, 1.001) - path_position(s, type, 1.0)).norm() / 0.001;
    EXPECT_NEAR(step, 0.01, 1e-6) << to_string(type);
  }
  s.accel_mps2 = 0.004;
  const double v2 =
      (path_position(s, MotionType::kAccel, 2.0005) - path_position(s, MotionType::kAccel, 1.9995)).norm() /
      0.001;
  EXPECT_NEAR(v2, 0.01 + 0.004 * 2, 1e-6);
}

TEST(EpisodeSetup, ImpossibleBandsAreAnError) {
  Scenario s = default_scenario();
  s.motion.speed_mps = {0.2, 0.2};
  s.workspace.path_check_s = 60;
  EXPECT_THROW(draw_episode_setup(s, 1), ScenarioError);
}

}  // namespace vsgrasp::runs
