// The resolved scenario (`vsgrasp config`, manifest.json): every key with its value, it loads back to
// the same text and hash, --set overrides land in it, and a change of any value changes the hash.
#include "runs/scenario/scenario_yaml.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "runs/scenario/scenario_error.h"
#include "runs/scenario/scenario_overrides.h"

namespace vsgrasp::runs {
namespace {
namespace fs = std::filesystem;

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("vsgrasp_resolved_" + name + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

TEST(ResolvedScenario, LoadsBackToTheSameTextForEveryShippedScenario) {
  for (const auto& e : fs::directory_iterator(std::string(VSGRASP_ASSETS_DIR) + "/scenarios")) {
    const Scenario s = load_scenario(e.path().string());
    const std::string text = scenario_yaml(s);
    const Scenario again = load_scenario(write_temp(e.path().stem().string(), text));
    EXPECT_EQ(scenario_yaml(again), text) << e.path();
    EXPECT_EQ(scenario_hash(again), scenario_hash(s)) << e.path();
  }
}

TEST(ResolvedScenario, HoldsEveryDefaultAndTheOverrides) {
  const Scenario s =
      load_scenario("", {{"motion.speed_mps", "0.02"}, {"controller.kalman.max_missed_frames", "3"}});
  EXPECT_DOUBLE_EQ(s.motion.speed_mps.min, 0.02);
  EXPECT_EQ(s.controller.kalman_max_missed_frames, 3);
  const std::string text = scenario_yaml(s);
  for (const char* key : {"episode_timeout_s:", "speed_mps: {min: 0.02, max: 0.02}", "max_missed_frames: 3",
                          "fallback_err_px:", "opposing_dot:", "pixel_noise_std:"})
    EXPECT_NE(text.find(key), std::string::npos) << key << " missing in\n" << text;
  EXPECT_NE(scenario_hash(s), scenario_hash(load_scenario("")));
  EXPECT_EQ(scenario_hash(load_scenario("")),
            scenario_hash(load_scenario("", {{"motion.speed_mps", "0.01"}})))
      << "setting a key to its default is the same scenario";
}

TEST(ResolvedScenario, OverridesAreCheckedLikeTheFile) {
  EXPECT_THROW(load_scenario("", {{"motion.speed_mps", "1"}}), ScenarioError);
  EXPECT_THROW(load_scenario("", {{"motion.nope", "1"}}), ScenarioError);
  EXPECT_THROW(parse_override("motion.speed_mps"), ScenarioError);
  EXPECT_THROW(parse_override("=1"), ScenarioError);
  EXPECT_THROW(load_scenario("", {{"camera.width", "64"}, {"camera.width.x", "1"}}), ScenarioError);
  EXPECT_EQ(parse_override("a.b={min: 1, max: 2}").value, "{min: 1, max: 2}");
}

}  // namespace
}  // namespace vsgrasp::runs
