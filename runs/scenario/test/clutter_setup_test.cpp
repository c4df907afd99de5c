// clutter.*: the keys are read and refused like every other; the boxes' draws come from their own stream
// (the cube's are those of clutter.boxes 0), lie in clutter.distance_m and keep off the tray.
#include "runs/scenario/clutter_setup.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "runs/scenario/episode_setup.h"
#include "runs/scenario/scenario_error.h"
#include "runs/scenario/seeding.h"

namespace vsgrasp::runs {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::vector<ScenarioOverride>& overrides) {
  try {
    load_scenario("", overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ScenarioError";
  return "";
}

TEST(ClutterKeys, AreReadWithTheirDefaults) {
  const Scenario d = load_scenario("");
  EXPECT_EQ(d.clutter.boxes, 0);
  EXPECT_EQ(d.clutter.colour, "other");
  EXPECT_EQ(d.clutter.motion, "static");
  const Scenario s = load_scenario("", {{"clutter.boxes", "3"},
                                        {"clutter.colour", "cube"},
                                        {"clutter.motion", "line"},
                                        {"clutter.speed_mps", "{min: 0.01, max: 0.02}"},
                                        {"clutter.size_m", "[0.04, 0.06, 0.02]"},
                                        {"clutter.distance_m", "0.3"},
                                        {"clutter.mass_kg", "0.5"},
                                        {"clutter.rgb", "[0.2, 0.2, 0.9]"}});
  EXPECT_EQ(s.clutter.boxes, 3);
  EXPECT_EQ(s.clutter.colour, "cube");
  EXPECT_EQ(s.clutter.motion, "line");
  EXPECT_EQ(s.clutter.speed_mps.max, 0.02);
  EXPECT_EQ(s.clutter.size_m[1], 0.06);
  EXPECT_EQ(s.clutter.distance_m.min, 0.3);
  EXPECT_EQ(s.clutter.mass_kg, 0.5);
  EXPECT_EQ(s.clutter.rgb[2], 0.9);
}

TEST(ClutterKeys, BadValuesAreRefusedNamingTheKey) {
  std::string msg = error_of({{"clutter.boxes", "4"}});
  EXPECT_NE(msg.find("clutter.boxes"), std::string::npos) << msg;
  msg = error_of({{"clutter.colour", "purple"}});
  EXPECT_NE(msg.find("{other, cube}"), std::string::npos) << msg;
  msg = error_of({{"clutter.motion", "circle"}});
  EXPECT_NE(msg.find("{static, line}"), std::string::npos) << msg;
  msg = error_of({{"clutter.size_m", "[0.05, 0.05]"}});
  EXPECT_NE(msg.find("clutter.size_m"), std::string::npos) << msg;
  msg = error_of({{"clutter.wheels", "4"}});
  EXPECT_NE(msg.find("clutter.wheels"), std::string::npos) << msg;
  // an "other" colour the detectors would take for the cube's top (paper.yaml's green)
  msg = error_of({{"clutter.boxes", "1"},
                  {"scene.cube_top_rgb", "[0.1, 0.8, 0.2]"},
                  {"scene.lighting", "flat"},
                  {"perception.method", "top_colour"},
                  {"clutter.rgb", "[0.12, 0.75, 0.2]"}});
  EXPECT_NE(msg.find("clutter.rgb"), std::string::npos) << msg;
  EXPECT_NE(msg.find("scene.cube_top_rgb"), std::string::npos) << msg;
}

TEST(ClutterDraws, LeaveTheCubesDrawsAsTheyWere) {
  const Scenario plain = load_scenario("");
  for (const char* motion : {"static", "line"}) {
    const Scenario cluttered =
        load_scenario("", {{"clutter.boxes", "3"}, {"clutter.motion", motion}, {"clutter.colour", "cube"}});
    for (std::uint64_t i = 0; i < 40; ++i) {
      const auto a = draw_episode_setup(plain, episode_seed(7, i));
      const auto b = draw_episode_setup(cluttered, episode_seed(7, i));
      EXPECT_TRUE(a.clutter.empty());
      ASSERT_EQ(b.clutter.size(), 3u);
      EXPECT_EQ(a.cube_start_xy, b.cube_start_xy);
      EXPECT_EQ(a.cube_yaw_rad, b.cube_yaw_rad);
      EXPECT_EQ(a.heading_rad, b.heading_rad);
      EXPECT_EQ(a.speed_mps, b.speed_mps);
      EXPECT_EQ(a.draws, b.draws);
      EXPECT_EQ(a.light.azimuth_rad, b.light.azimuth_rad);
    }
  }
}

TEST(ClutterDraws, KeepOffTheTrayAndEachOtherOnTheTable) {
  const Scenario s = load_scenario(
      "",
      {{"clutter.boxes", "3"}, {"clutter.motion", "line"}, {"clutter.speed_mps", "{min: 0.005, max: 0.02}"}});
  const Eigen::Vector2d size(s.clutter.size_m[0], s.clutter.size_m[1]);
  int moving = 0;
  for (std::uint64_t i = 0; i < 30; ++i) {
    const auto setup = draw_episode_setup(s, episode_seed(3, i));
    ASSERT_EQ(setup.clutter.size(), 3u);
    for (std::size_t k = 0; k < setup.clutter.size(); ++k) {
      const ClutterBoxSetup& b = setup.clutter[k];
      const double d = (b.start_xy - setup.cube_start_xy).norm();
      EXPECT_GE(d, s.clutter.distance_m.min - 1e-12);
      EXPECT_LE(d, s.clutter.distance_m.max + 1e-12);
      EXPECT_GE(b.speed_mps, 0.005);
      moving += b.speed_mps > 0;
      for (double t = 0; t <= s.workspace.path_check_s; t += 0.1) {
        const Eigen::Vector2d p = b.position_xy(t);
        EXPECT_FALSE(
            rectangles_overlap(p, size, b.yaw_rad, path_position(setup, s.motion.type, t), kTraySizeXyM, 0))
            << "box " << k << " on the tray at t=" << t;
        EXPECT_LT((p - kTableCentreXyM).cwiseAbs().maxCoeff(), 0.5 * kTableSizeXyM.maxCoeff());
        for (std::size_t o = 0; o < k; ++o)
          EXPECT_FALSE(rectangles_overlap(p, size, b.yaw_rad, setup.clutter[o].position_xy(t), size,
                                          setup.clutter[o].yaw_rad));
      }
    }
  }
  EXPECT_EQ(moving, 90);
}

TEST(ClutterDraws, ADistanceThatAlwaysTouchesTheTrayIsRefused) {
  const Scenario s = load_scenario("", {{"clutter.boxes", "1"}, {"clutter.distance_m", "0.1"}});
  try {
    draw_episode_setup(s, episode_seed(1, 0));
    ADD_FAILURE() << "no ScenarioError";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("clutter.distance_m"), std::string::npos) << e.what();
  }
}

TEST(RectanglesOverlap, SeparatingAxes) {
  const Eigen::Vector2d unit(1, 1);
  EXPECT_TRUE(rectangles_overlap({0, 0}, unit, 0, {0.9, 0}, unit, 0));
  EXPECT_FALSE(rectangles_overlap({0, 0}, unit, 0, {1.1, 0}, unit, 0));
  // turned by 45 deg, the corner reaches sqrt(2)/2 = 0.707 out
  EXPECT_TRUE(rectangles_overlap({0, 0}, unit, 0, {1.15, 0}, unit, M_PI / 4));
  EXPECT_FALSE(rectangles_overlap({0, 0}, unit, 0, {1.25, 0}, unit, M_PI / 4));
  EXPECT_FALSE(rectangles_overlap({0, 0}, unit, M_PI / 4, {1.2, 1.2}, unit, M_PI / 4));
}

}  // namespace
}  // namespace vsgrasp::runs
