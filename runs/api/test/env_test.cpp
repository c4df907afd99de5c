// The stepping environment without the camera (EnvConfig::camera_image false, the privileged state
// observation): the same physics as with it, no image, a detection that says why. Its servo action mode:
// ibvs's own speeds handed back on every servo frame give ibvs's episode; resets abandon an episode.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "runs/api/env.h"
#include "runs/batch/episode_pool.h"
#include "runs/episode/episode_runner.h"
#include "runs/scenario/scenario_error.h"
#include "runs/scenario/seeding.h"

namespace vsgrasp::runs {
namespace {

EnvConfig paper(bool camera_image) {
  EnvConfig c;
  c.scenario_file = VSGRASP_SOURCE_DIR "/assets/scenarios/paper.yaml";
  c.camera_image = camera_image;
  return c;
}

TEST(EnvWithoutCamera, StepsTheSamePhysicsAndRendersNothing) {
  Env with(paper(true)), without(paper(false));
  EXPECT_TRUE(with.camera_image());
  EXPECT_FALSE(without.camera_image());
  ASSERT_FALSE(with.reset(5).has_value());
  ASSERT_FALSE(without.reset(5).has_value());
  Action a;
  a.qdot_radps << 0.2, -0.1, 0.15, 0.3, -0.2;
  for (int i = 0; i < 20; ++i) {
    with.step(a);
    without.step(a);
    ASSERT_EQ(with.input().joints.q_rad, without.input().joints.q_rad) << "frame " << i;
    EXPECT_EQ(with.truth().cube_pose.translation(), without.truth().cube_pose.translation());
    for (int k = 0; k < 4; ++k) {
      ASSERT_EQ(with.truth().true_px[k].has_value(), without.truth().true_px[k].has_value());
      if (with.truth().true_px[k]) {
        EXPECT_EQ(*with.truth().true_px[k], *without.truth().true_px[k]);
      }
      EXPECT_FALSE(without.input().corners.visible[k]);
    }
    EXPECT_EQ(without.face_status(), "not_rendered");
  }
  EXPECT_THROW(without.image_rgb(), std::logic_error);
  EXPECT_NE(with.image_rgb(), nullptr);
  without.close();
  EXPECT_TRUE(without.closed());
  EXPECT_THROW(without.reset(1), std::logic_error);
}

}  // namespace
}  // namespace vsgrasp::runs

namespace vsgrasp::runs {
namespace {

/// results.jsonl's line without what depends on the machine (wall times) or on the controller's name.
nlohmann::ordered_json comparable(const EpisodeResult& r) {
  nlohmann::ordered_json j = to_json(r);
  for (const char* key : {"wall_s", "realtime_factor", "net_frames", "servo_frames", "net_share"})
    j.erase(key);
  return j;
}

TEST(EnvServoActions, IbvsOwnSpeedsEachServoFrameAreTheIbvsEpisode) {
  EnvConfig config = paper(true);
  config.servo_actions = true;
  Env env(config);
  std::optional<EpisodeResult> stepped = env.reset(11);
  int steps = 0;
  while (!stepped) {
    const EnvStep s = env.step_servo(env.servo_input().qdot_radps);  // the image-Jacobian step itself
    stepped = s.result;
    ++steps;
  }
  EXPECT_GT(steps, 20) << "the stage servoes on many frames";
  EXPECT_THROW(env.step_servo(control::Vector5d::Zero()), std::logic_error) << "the episode has ended";

  const Scenario scenario = env.scenario();
  RunOptions options;
  options.write_trajectory = false;
  const auto renderer = quiet_renderer();
  EpisodeResources resources;
  resources.renderer = renderer.get();
  const EpisodeResult ran =
      run_episode(scenario, options, resources, 0, episode_seed(11, 0), std::filesystem::path());
  EXPECT_EQ(comparable(*stepped).dump(), comparable(ran).dump());
}

TEST(EnvServoActions, ResetAbandonsARunningEpisodeAndCloseEndsTheThread) {
  EnvConfig config = paper(true);
  config.servo_actions = true;
  Env env(config);
  ASSERT_FALSE(env.reset(3).has_value());
  for (int i = 0; i < 3; ++i) env.step_servo(env.servo_input().qdot_radps);
  ASSERT_FALSE(env.reset(3).has_value()) << "a new episode while one waits for its action";
  const double t0 = env.servo_time_s();
  ASSERT_FALSE(env.reset(3).has_value());
  EXPECT_EQ(env.servo_time_s(), t0) << "the same seed reaches its first servo frame at the same time";
  Action full;
  EXPECT_THROW(env.step(full), std::logic_error);
  control::Vector5d too_fast = control::Vector5d::Zero();
  too_fast[0] = 100;
  EXPECT_THROW(env.step_servo(too_fast), std::invalid_argument);
  env.close();
  EXPECT_THROW(env.reset(1), std::logic_error);
}

TEST(EnvServoActions, NeedsTheCamera) {
  EnvConfig config = paper(false);
  config.servo_actions = true;
  EXPECT_THROW(Env{config}, ScenarioError);
}

}  // namespace
}  // namespace vsgrasp::runs
