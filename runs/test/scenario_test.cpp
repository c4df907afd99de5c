#include "runs/scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace vsgrasp::runs {
namespace {

namespace fs = std::filesystem;

class ScenarioFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("vsgrasp_scenario_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) {
    const fs::path p = dir_ / "s.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  // The message of the ScenarioError that loading `text` throws.
  std::string error_of(const std::string& text) {
    const std::string path = write(text);
    try {
      load_scenario(path);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no ScenarioError for:\n" << text;
    return "";
  }
  fs::path dir_;
};

TEST_F(ScenarioFile, EmptyFileGivesTheDefaults) {
  const Scenario s = load_scenario(write("{}\n"));
  EXPECT_EQ(s.motion.type, MotionType::kLine);
  EXPECT_DOUBLE_EQ(s.motion.speed_mps.min, 0.010);
  EXPECT_EQ(s.camera.width, 640);
}

TEST_F(ScenarioFile, ReadsNestedValuesAndIntervals) {
  const Scenario s = load_scenario(
      write("name: x\nmotion: {type: circle, speed_mps: {min: 0.01, max: 0.02}, circle_radius_m: 0.07}\n"
            "camera: {width: 320, height: 240}\n"));
  EXPECT_EQ(s.name, "x");
  EXPECT_EQ(s.motion.type, MotionType::kCircle);
  EXPECT_DOUBLE_EQ(s.motion.speed_mps.max, 0.02);
  EXPECT_DOUBLE_EQ(s.motion.circle_radius_m, 0.07);
  EXPECT_EQ(s.camera.height, 240);
}

TEST_F(ScenarioFile, UnknownKeyIsNamedWithTheAllowedOnes) {
  const std::string msg = error_of("cube:\n  mass_kg: 0.1\n  colour: red\n");
  EXPECT_NE(msg.find("s.yaml:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'cube.colour'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("mass_kg"), std::string::npos) << msg;  // the allowed keys are listed
}

TEST_F(ScenarioFile, WrongTypeIsNamed) {
  const std::string msg = error_of("camera:\n  width: wide\n");
  EXPECT_NE(msg.find("'camera.width'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected a number in [64, 4096]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'wide'"), std::string::npos) << msg;
}

TEST_F(ScenarioFile, NegativeSpeedIsOutOfRange) {
  const std::string msg = error_of("motion:\n  speed_mps: -0.01\n");
  EXPECT_NE(msg.find("'motion.speed_mps'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("allowed [0, 0.2]"), std::string::npos) << msg;
}

TEST_F(ScenarioFile, NanIsRejected) {
  const std::string msg = error_of("cube:\n  mass_kg: .nan\n");
  EXPECT_NE(msg.find("'cube.mass_kg'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("finite"), std::string::npos) << msg;
}

TEST_F(ScenarioFile, MissingFileIsNamed) {
  try {
    load_scenario((dir_ / "nope.yaml").string());
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.yaml: scenario file not found"), std::string::npos)
        << e.what();
  }
}

TEST_F(ScenarioFile, MalformedYamlGivesTheLine) {
  const std::string msg = error_of("cube:\n  mass_kg: [0.1\n");
  EXPECT_NE(msg.find("not valid YAML"), std::string::npos) << msg;
}

TEST_F(ScenarioFile, BadChoiceListsTheChoices) {
  const std::string msg = error_of("motion: {type: zigzag}\n");
  EXPECT_NE(msg.find("{line, accel, circle}"), std::string::npos) << msg;
}

TEST_F(ScenarioFile, IntervalMinAboveMaxIsRejected) {
  const std::string msg = error_of("cube: {yaw_deg: {min: 10, max: -10}}\n");
  EXPECT_NE(msg.find("min must not exceed max"), std::string::npos) << msg;
}

TEST_F(ScenarioFile, ControllerSectionReadsEveryKeyType) {
  const Scenario s = load_scenario(
      write("controller:\n  variant: kalman\n  gain_per_s: 8\n  depth_mode: reference\n  align_frames: 4\n"
            "  kalman: {process_std_pxps2: 20, max_missed_frames: 3}\n"));
  EXPECT_EQ(s.controller.variant, "kalman");
  EXPECT_DOUBLE_EQ(s.controller.gain_per_s, 8.0);
  EXPECT_EQ(s.controller.depth_mode, "reference");
  EXPECT_EQ(s.controller.align_frames, 4);
  EXPECT_DOUBLE_EQ(s.controller.kalman_process_std_pxps2, 20.0);
  EXPECT_EQ(s.controller.kalman_max_missed_frames, 3);
  EXPECT_DOUBLE_EQ(s.controller.kalman_measurement_std_px, 0.5);  // default kept
  EXPECT_EQ(load_scenario(write("{}\n")).controller.variant, "feedforward");
}

TEST_F(ScenarioFile, ControllerSectionIsStrict) {
  std::string msg = error_of("controller: {variant: pid}\n");  // choice
  EXPECT_NE(msg.find("'controller.variant'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("{plain, kalman, feedforward}"), std::string::npos) << msg;
  msg = error_of("controller: {gain_per_s: 0}\n");  // number out of range
  EXPECT_NE(msg.find("'controller.gain_per_s'"), std::string::npos) << msg;
  msg = error_of("controller: {align_frames: 2.5}\n");  // integer
  EXPECT_NE(msg.find("'controller.align_frames'"), std::string::npos) << msg;
  msg = error_of("controller: {kalman: {noise: 1}}\n");  // unknown nested key
  EXPECT_NE(msg.find("'controller.kalman.noise'"), std::string::npos) << msg;
  msg = error_of("controller: {visual_min_height_m: 0.15}\n");  // cross-field: above the approach height
  EXPECT_NE(msg.find("controller.visual_min_height_m"), std::string::npos) << msg;
}

TEST(ShippedScenarios, AllLoad) {
  for (const char* name : {"paper", "fast", "accel", "circle"}) {
    const std::string path = std::string(VSGRASP_ASSETS_DIR) + "/scenarios/" + name + ".yaml";
    EXPECT_NO_THROW(load_scenario(path)) << path;
    EXPECT_EQ(load_scenario(path).name, name);
  }
}

}  // namespace
}  // namespace vsgrasp::runs
