// Settings that run but cannot do what a user likely wants are named; the shipped scenarios have none.
#include "runs/scenario/scenario_warnings.h"

#include <gtest/gtest.h>

namespace vsgrasp::runs {
namespace {

bool names(const std::vector<std::string>& warnings, const std::string& key) {
  for (const auto& w : warnings)
    if (w.find(key) != std::string::npos) return true;
  return false;
}

TEST(ScenarioWarnings, KeysThatDoNothingOrCannotWorkAreNamed) {
  Scenario s = default_scenario();
  EXPECT_TRUE(scenario_warnings(s).empty());
  s.motion.accel_mps2 = 0.01;  // type line
  s.motion.circle_radius_m = 0.1;
  s.perception.method = "shading";  // default scene: lit, shadows, world light
  s.controller.depth_mode = "apparent_size";
  const auto w = scenario_warnings(s);
  EXPECT_EQ(w.size(), 4u);
  for (const char* key : {"'motion.accel_mps2'", "'motion.circle_radius_m'", "'perception.method' shading",
                          "'controller.depth_mode' apparent_size"})
    EXPECT_TRUE(names(w, key)) << key;
  s.camera.fov_y_deg = 45;  // accepted (the face fits the image at the pre-grasp), but the search loses it
  EXPECT_TRUE(names(scenario_warnings(s), "'camera.fov_y_deg' 45"));
  s.scene.shadows = false;  // the shading detector works without shadows
  EXPECT_FALSE(names(scenario_warnings(s), "'perception.method'"));
}

TEST(ScenarioWarnings, AGripThatCannotHoldTheCubeIsNamed) {
  Scenario s = default_scenario();
  s.cube.mass_kg = 1.0;  // 33 % of 2 x 1 x 15 N: measured to drop
  EXPECT_TRUE(names(scenario_warnings(s), "32.7 % of the grip's nominal friction"));
  s.cube.mass_kg = 0.5;  // 16 %: held 3 of 4
  EXPECT_TRUE(names(scenario_warnings(s), "16.4 %"));
  s.cube.mass_kg = 0.4;
  EXPECT_TRUE(scenario_warnings(s).empty());
}

TEST(ScenarioWarnings, ShippedScenariosHaveNone) {
  for (const char* name : {"paper", "fast", "accel", "circle", "shuttle", "wide", "realistic"}) {
    const std::string path = std::string(VSGRASP_ASSETS_DIR) + "/scenarios/" + name + ".yaml";
    EXPECT_TRUE(scenario_warnings(load_scenario(path)).empty()) << path;
  }
}

}  // namespace
}  // namespace vsgrasp::runs
