#include "runs/episode_setup.h"

#include <gtest/gtest.h>

#include <cmath>

#include "runs/scenario_error.h"
#include "runs/seeding.h"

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
