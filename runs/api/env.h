// A stepping environment over the episode loop (the Gymnasium Env pattern, in C++; the Python module's
// vsgrasp.Env wraps it): reset() draws an episode exactly as `vsgrasp run --seed S` draws its episodes,
// step(action) gives one camera frame's action (Action: joint speed targets and the gripper command,
// phases as in action_controller.h) and runs the physics to the next camera frame. The observation is
// the camera frame (image, detected corners) and the joint readings; the simulator's ground truth is
// there too, apart, for logging and tests (truth()). The same judge as `vsgrasp run` ends the episode.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/ibvs_controller.h"
#include "runs/api/action_controller.h"
#include "runs/episode/episode_result.h"
#include "runs/episode/episode_truth.h"
#include "runs/scenario/run_options.h"
#include "runs/scenario/scenario.h"

namespace vsgrasp::render {
class Renderer;
}

namespace vsgrasp::runs {

class Episode;
class ServoStepper;

struct EnvConfig {
  std::string scenario_file;      // "" = the built-in set-up
  std::vector<std::string> sets;  // KEY=VALUE scenario overrides, as --set
  std::string urdf_path;          // "" = assets/rvm2/rvm2.urdf
  /// false: no EGL context, no render and no perception: only the joint readings and the ground truth
  /// (the privileged state observation); image_rgb() is then refused and face_status() "not_rendered".
  bool camera_image = true;
  /// true: the servo action mode (runs/api/servo_stepper.h): ibvs's grasp stage runs every phase, and a
  /// step (step_servo) gives the five joint speeds of one frame on which it servoes. Needs camera_image.
  bool servo_actions = false;
};

/// What one step gives beside the observation.
struct EnvStep {
  double reward = 0;                    // 1 on the frame the judge declares success, else 0
  bool terminated = false;              // the episode ended with an outcome other than timeout
  bool truncated = false;               // the episode reached scenario.episode_timeout_s
  std::optional<EpisodeResult> result;  // once the episode ended
};

class Env {
 public:
  /// Loads and checks the scenario and creates the EGL context. Throws ScenarioError (a bad file, key or
  /// value, naming it) or render::EglError.
  explicit Env(const EnvConfig& config);
  ~Env();
  Env(const Env&) = delete;
  Env& operator=(const Env&) = delete;

  /// Starts an episode: with a seed, episode `episode` (default 0) of that base seed; without, the next
  /// episode of the last base seed (1 before any). Returns the result when the episode ended before its
  /// first camera frame (servo mode: before its first servo frame).
  std::optional<EpisodeResult> reset(std::optional<std::uint64_t> seed = std::nullopt, int episode = 0);
  /// Throws std::invalid_argument naming the joint and the range for an action beyond Table 1 (the
  /// episode goes on), std::logic_error without a running episode or in the servo action mode.
  EnvStep step(const Action& action);
  /// The servo action mode's step: the servo law's joint speeds for the current servo frame; runs to the
  /// next servo frame (the stage's other phases in between) or the episode's end. Throws as step().
  EnvStep step_servo(const control::Vector5d& qdot_radps);
  /// The current servo frame's figures (what a ServoLaw's command() gets) and time; servo mode only.
  const control::IbvsOutput& servo_input() const;
  double servo_time_s() const;
  bool servo_actions() const { return servo_actions_; }
  /// Frees the episode and the EGL context; afterwards only close() and closed() may be called.
  void close();
  bool closed() const { return closed_; }
  /// Whether frames are rendered and perceived (EnvConfig::camera_image).
  bool camera_image() const { return camera_image_; }

  bool running() const;
  /// The current episode's state; throws std::logic_error before the first reset() or after close().
  /// The eye-in-hand image: height x width x 3 bytes, RGB, row-major (what perception saw, before lens
  /// undistortion), overwritten in place by step(). Throws std::logic_error without camera_image.
  const std::uint8_t* image_rgb() const;
  int image_width() const { return scenario_.camera.width; }
  int image_height() const { return scenario_.camera.height; }
  /// The detector's verdict on the frame: "found", or why not ("not_found", "cut_by_border", ...).
  std::string face_status() const;
  /// What a controller gets on this frame: the detected corners and the joint readings.
  const control::ControllerInput& input() const;
  EpisodeTruth truth() const;
  GraspPhase phase() const;
  int episode() const { return episode_; }
  std::uint64_t base_seed() const { return base_seed_; }
  /// The image buffers of frame() stay valid (and unchanged) for as long as a copy of this pointer
  /// lives, also after reset() and close(); step() overwrites them in place.
  std::shared_ptr<const void> frame_owner() const;

  const Scenario& scenario() const { return scenario_; }
  /// s*: the top-face corners as the camera sees them at the grasp stage's approach pose (its reference in
  /// track), px, clockwise from the top left.
  control::Corners2d reference_corners_px() const;
  const control::ArmKinematics& arm() const { return arm_; }
  double frame_period_s() const;

 private:
  struct Session;
  const Episode& current() const;
  void check_step(const char* what) const;

  Scenario scenario_;
  RunOptions options_;
  std::string urdf_path_;
  control::ArmKinematics arm_;
  bool camera_image_ = true;
  bool servo_actions_ = false;
  std::unique_ptr<render::Renderer> renderer_;  // the full action mode's; null without camera_image
  std::unique_ptr<ServoStepper> stepper_;       // the servo action mode's episodes (their own renderer)
  std::shared_ptr<Session> session_;
  bool started_ = false, ended_ = false, closed_ = false;
  std::uint64_t base_seed_ = 1;
  int episode_ = -1;
};

}  // namespace vsgrasp::runs
