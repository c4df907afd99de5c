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

// noise and blur: the last value that still grasps every episode gets no warning, the next one does
TEST(ScenarioWarnings, NoiseAndBlurTheTopColourDetectorCannotTakeAreNamedWithTheDetectorThatWorks) {
  struct Case {
    double CameraSpec::*key;
    const char* name;
    double holds, fails;
    const char* warning;
  };
  for (const Case& k : {Case{&CameraSpec::pixel_noise_std, "'camera.pixel_noise_std'", 4.0, 5.0,
                             "'camera.pixel_noise_std' 5 with perception.method top_colour"},
                        Case{&CameraSpec::exposure_s, "'camera.exposure_s'", 0.01, 0.02,
                             "'camera.exposure_s' 0.02 with perception.method top_colour"}}) {
    Scenario s = default_scenario();
    s.perception.method = "top_colour";
    s.camera.*k.key = k.holds;
    EXPECT_FALSE(names(scenario_warnings(s), k.name)) << k.name;
    s.camera.*k.key = k.fails;
    const auto w = scenario_warnings(s);
    ASSERT_TRUE(names(w, k.warning)) << k.name;
    EXPECT_TRUE(names(w, "perception.method: model with scene.cube_top_rgb: same")) << k.name;
    s.perception.method = "model";  // the robust detector (in a lit scene up to sigma 25): no warning
    EXPECT_FALSE(names(scenario_warnings(s), k.name)) << k.name;
  }
}

TEST(ScenarioWarnings, NoiseTheOneColourDetectorsCannotTakeIsNamed) {
  Scenario s = default_scenario();  // lit, the model detector
  s.camera.pixel_noise_std = 25.0;
  EXPECT_FALSE(names(scenario_warnings(s), "'camera.pixel_noise_std'"));
  s.camera.pixel_noise_std = 30.0;
  EXPECT_TRUE(
      names(scenario_warnings(s), "'camera.pixel_noise_std' 30 with perception.method model in a lit"));
  s.scene.lighting = "flat";  // the model detector holds to sigma 50 there
  EXPECT_FALSE(names(scenario_warnings(s), "'camera.pixel_noise_std'"));
  s.perception.method = "shading";
  s.camera.pixel_noise_std = 20.0;
  EXPECT_FALSE(names(scenario_warnings(s), "'camera.pixel_noise_std'"));
  s.camera.pixel_noise_std = 30.0;
  const auto w = scenario_warnings(s);
  ASSERT_TRUE(names(w, "'camera.pixel_noise_std' 30 with perception.method shading"));
  EXPECT_TRUE(names(w, "perception.method: model holds"));
}

// Coulomb: the lift needs m (g + a_lift) <= 2 mu F_n, a_lift = 0.05 m/s within one 20.8 ms frame
TEST(ScenarioWarnings, AGripThatCannotHoldTheCubeIsNamed) {
  Scenario s = default_scenario();
  s.cube.mass_kg = 2.0;  // 2 x (9.81 + 2.40) = 24.4 N of 2 x 1 x 15 = 30 N: holds
  EXPECT_TRUE(scenario_warnings(s).empty());
  s.cube.friction = 0.5;  // 24.4 N > 15 N
  const auto w = scenario_warnings(s);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(names(w,
                    "m (g + a_lift) = 2.00 kg x (9.81 + 2.40) m/s^2 = 24.42 N > 2 mu F_n = 2 x 0.50 x "
                    "15.00 N = 15.00 N"))
      << w[0];
  EXPECT_TRUE(names(w, "below 1.23 kg")) << w[0];
  s.cube.mass_kg = 1.2;  // 14.65 N: holds
  EXPECT_TRUE(scenario_warnings(s).empty());
  s.cube.mass_kg = 1.3;
  EXPECT_FALSE(scenario_warnings(s).empty());
  s.cube.friction = 1.0;
  s.grasp.close_force_n = 5;  // 2 x 1 x 5 = 10 N < 1.3 x 12.21 = 15.9 N
  EXPECT_TRUE(names(scenario_warnings(s), "2 mu F_n = 2 x 1.00 x 5.00 N = 10.00 N"));
}

TEST(ScenarioWarnings, ShippedScenariosHaveNone) {
  for (const char* name : {"paper", "fast", "accel", "circle", "shuttle", "wide", "realistic"}) {
    const std::string path = std::string(VSGRASP_ASSETS_DIR) + "/scenarios/" + name + ".yaml";
    EXPECT_TRUE(scenario_warnings(load_scenario(path)).empty()) << path;
  }
}

}  // namespace
}  // namespace vsgrasp::runs
