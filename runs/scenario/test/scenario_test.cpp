#include "runs/scenario/scenario.h"

#include <gtest/gtest.h>

#include "runs/episode/camera_rig.h"
#include "runs/scenario/episode_setup.h"
#include "runs/scenario/scenario_overrides.h"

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
  // new scenarios look like a camera's view: lit with shadows, a one-colour cube, the model
  // detector (the shipped scenarios state the published look)
  EXPECT_EQ(s.scene.lighting, "lit");
  EXPECT_TRUE(s.scene.shadows);
  EXPECT_TRUE(s.scene.cube_top_rgb.empty());
  EXPECT_EQ(s.perception.method, "model");
  const Scenario paper = load_scenario(std::string(VSGRASP_ASSETS_DIR) + "/scenarios/paper.yaml");
  EXPECT_EQ(paper.scene.lighting, "flat");
  EXPECT_EQ(paper.perception.method, "top_colour");
  EXPECT_EQ(paper.scene.cube_top_rgb, published_look().cube_top_rgb);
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

// yaml-cpp 0.7's LoadAll never returns on these (an empty document again and again, allocating); found by
// the scenario fuzzer (tests/fuzz/regressions/scenario_yaml/)
TEST_F(ScenarioFile, TextTheYamlParserCannotReadPastIsInvalidYamlNotAHang) {
  for (const std::string text : {",", ",# comment\nname: x\n", "name: x\n,\n"}) {
    const std::string msg = error_of(text);
    EXPECT_NE(msg.find("not valid YAML"), std::string::npos) << text << " -> " << msg;
  }
  ScenarioOverride comma{"motion.speed_mps", ","};
  YAML::Node tree(YAML::NodeType::Map);
  EXPECT_THROW(apply_override(tree, comma), ScenarioError);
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

TEST_F(ScenarioFile, SceneAndSensorKeysAreRead) {
  const Scenario s =
      load_scenario(write("scene: {lighting: lit, light_elevation_deg: {min: 60, max: 70}, shadows: false,\n"
                          "        cube_top_rgb: [0.2, 0.7, 0.2]}\n"
                          "perception: {method: top_colour}\n"
                          "camera: {exposure_s: 0.01, distortion: [-0.1, 0.01, 0, 0, 0], shot_noise: true,\n"
                          "         gain_e_per_dn: 8, read_noise_e: 16}\n"));
  EXPECT_EQ(s.scene.lighting, "lit");
  EXPECT_DOUBLE_EQ(s.scene.light_elevation_deg.min, 60.0);
  EXPECT_FALSE(s.scene.shadows);
  EXPECT_DOUBLE_EQ(s.scene.cube_top_rgb[1], 0.7);
  const sensor::SensorSpec spec = sensor_spec(s.camera);
  EXPECT_DOUBLE_EQ(spec.exposure_s, 0.01);
  EXPECT_DOUBLE_EQ(spec.distortion.k1, -0.1);
  EXPECT_TRUE(spec.shot_noise);
  EXPECT_DOUBLE_EQ(spec.read_noise_e / spec.gain_e_per_dn, 2.0);
}

TEST_F(ScenarioFile, CameraMountedLightIsAPointLightAtTheCamera) {
  const Scenario s =
      load_scenario(write("scene: {lighting: lit, light_mount: camera, light_offset_m: [0, 0.02, 0]}\n"));
  const render::Lighting lighting = scene_lighting(s.scene, EpisodeLight{});
  EXPECT_EQ(lighting.mode, render::LightingMode::kLit);
  EXPECT_EQ(lighting.type, render::LightType::kPoint);
  render::Camera camera;
  camera.world_T_optical.translation() = Eigen::Vector3d(0.4, 0.1, 0.3);
  camera.world_T_optical.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  render::Scene frame;
  frame.lighting = lighting;
  place_light(s.scene, camera, frame);
  EXPECT_TRUE(frame.lighting.position_m.isApprox(camera.world_T_optical * Eigen::Vector3d(0, 0.02, 0)));
  const Scenario world_light = load_scenario(write("scene: {lighting: lit}\n"));
  EXPECT_EQ(scene_lighting(world_light.scene, EpisodeLight{}).type, render::LightType::kDirectional);
  EXPECT_NE(error_of("scene: {light_mount: ceiling}\n").find("{world, camera}"), std::string::npos);
}

TEST_F(ScenarioFile, SceneAndSensorValuesAreChecked) {
  std::string msg = error_of("camera: {exposure_s: -0.001}\n");
  EXPECT_NE(msg.find("'camera.exposure_s'"), std::string::npos) << msg;
  msg = error_of("camera: {exposure_s: 0.03}\n");  // longer than the 20 ms period
  EXPECT_NE(msg.find("camera.exposure_s"), std::string::npos) << msg;
  EXPECT_NE(msg.find("camera period"), std::string::npos) << msg;
  msg = error_of("camera: {distortion: [-0.6, 0, 0, 0, 0]}\n");  // folds inside the image corners
  EXPECT_NE(msg.find("camera.distortion"), std::string::npos) << msg;
  EXPECT_NE(msg.find("folds"), std::string::npos) << msg;
  msg = error_of("camera: {distortion: [0.1, 0]}\n");
  EXPECT_NE(msg.find("list of 5 numbers"), std::string::npos) << msg;
  msg = error_of("scene: {lighting: raytraced}\n");
  EXPECT_NE(msg.find("'scene.lighting'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("{flat, lit}"), std::string::npos) << msg;
  msg = error_of("scene: {cube_top_rgb: none}\n");
  EXPECT_NE(msg.find("'same' or a list of 3 numbers"), std::string::npos) << msg;
  msg = error_of("scene: {cube_top_rgb: same}\nperception: {method: top_colour}\n");
  EXPECT_NE(msg.find("scene.cube_top_rgb"), std::string::npos) << msg;
  msg = error_of("scene: {cube_top_rgb: [0.1, 0.8, 0.2]}\nperception: {method: model}\n");
  EXPECT_NE(msg.find("'perception.method' is 'model'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("scene.cube_top_rgb: same"), std::string::npos) << msg;
  msg = error_of("scene: {cube_top_rgb: [0.1, 0.8, 0.2]}\nperception: {method: shading}\n");
  EXPECT_NE(msg.find("'perception.method' is 'shading'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("scene.cube_top_rgb: same"), std::string::npos) << msg;
  msg = error_of("perception: {method: edges}\n");
  EXPECT_NE(msg.find("{top_colour, shading, model}"), std::string::npos) << msg;
  msg = error_of("scene: {tray_rgb: [0.7, 0.2, 0.1]}\n");  // the tray as red as the one-colour cube
  EXPECT_NE(msg.find("too close in colour"), std::string::npos) << msg;
  EXPECT_NE(msg.find("scene.tray_rgb"), std::string::npos) << msg;
  msg = error_of(
      "scene: {cube_top_rgb: [0.1, 0.8, 0.2], tray_rgb: [0.1, 0.8, 0.2]}\n"
      "perception: {method: top_colour}\n");  // the tray as green as the top face
  EXPECT_NE(msg.find("too close in colour"), std::string::npos) << msg;
  EXPECT_NE(msg.find("scene.tray_rgb"), std::string::npos) << msg;
  // a pale green top: apart from the beige table in flat shading, but a lit top whitens towards grey, the
  // way the top-colour detector then accepts, and reaches the table's chromaticity
  const std::string pale = "cube_top_rgb: [0.3, 0.6, 0.3]}\nperception: {method: top_colour}\n";
  msg = error_of("scene: {lighting: lit, " + pale);
  EXPECT_NE(msg.find("too close in colour"), std::string::npos) << msg;
  EXPECT_NE(msg.find("scene.table_rgb"), std::string::npos) << msg;
  EXPECT_NO_THROW(load_scenario(write("scene: {lighting: flat, " + pale)));
  msg = error_of("scene: {light_intensity: -1}\n");
  EXPECT_NE(msg.find("'scene.light_intensity'"), std::string::npos) << msg;
}

TEST(ShippedScenarios, AllLoad) {
  for (const char* name : {"paper", "fast", "accel", "circle", "shuttle", "wide", "realistic"}) {
    const std::string path = std::string(VSGRASP_ASSETS_DIR) + "/scenarios/" + name + ".yaml";
    EXPECT_NO_THROW(load_scenario(path)) << path;
    EXPECT_EQ(load_scenario(path).name, name);
  }
}

}  // namespace
}  // namespace vsgrasp::runs
