// Runs one episode end to end: builds a fresh world from the scenario and the episode's draws, renders
// the eye-in-hand camera at the camera rate, runs perception and the chosen controller through the grasp
// phases, judges the hold, and writes the episode's logs (and frames).
#pragma once

#include <any>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runs/controllers/controller_registry.h"
#include "runs/controllers/episode_controller.h"
#include "runs/episode/camera_rig.h"
#include "runs/episode/episode_result.h"
#include "runs/episode/episode_truth.h"
#include "runs/scenario/run_options.h"
#include "runs/scenario/scenario.h"
#include "sim/render/renderer.h"

namespace vsgrasp::runs {

/// What episodes of one run share: the renderer (one EGL context per run) and the robot description.
struct EpisodeResources {
  render::Renderer* renderer = nullptr;
  std::string urdf_path;  // empty: assets/rvm2/rvm2.urdf
  /// What the controller kind's prepare_batch() made for the run (firl: the weights its episodes start
  /// from; train: the learner that persists across episodes); empty for kinds without one.
  std::any controller_batch;
  /// Builds the closed-loop controller instead of the factory: the stepping environment's (whose caller
  /// acts), or a test's fake that misbehaves.
  std::function<std::unique_ptr<EpisodeController>(const ControllerContext&)> controller_override;
};

class EpisodeLoop;

/// One episode, one camera frame at a time: start() runs up to the first camera frame, each advance()
/// gives the controller the current frame, applies its command and runs the physics up to the next frame.
/// Both return the result once the episode has ended (then neither may be called again). run_episode()
/// is this loop with nothing between the calls.
class Episode {
 public:
  Episode(const Scenario& scenario, const RunOptions& options, const EpisodeResources& resources, int episode,
          std::uint64_t seed, const std::filesystem::path& episode_dir);
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  std::optional<EpisodeResult> start();
  std::optional<EpisodeResult> advance();

  GraspPhase phase() const;
  /// The current camera frame (image, detection, measurement; its true_px are ground truth).
  const CameraFrame& frame() const;
  /// What the controller gets on the current frame: perception output and joint readings.
  const control::ControllerInput& input() const;
  EpisodeTruth truth() const;
  double frame_period_s() const;
  const control::ArmKinematics& arm() const;
  const render::Intrinsics& intrinsics() const;

 private:
  std::unique_ptr<EpisodeLoop> loop_;
};

/// Runs episode `episode` with `seed`; writes trajectory.csv (and frames/) into `episode_dir`.
/// In-episode failures are outcomes (physics diverged, render failed, ...), not exceptions.
EpisodeResult run_episode(const Scenario& scenario, const RunOptions& options,
                          const EpisodeResources& resources, int episode, std::uint64_t seed,
                          const std::filesystem::path& episode_dir);

}  // namespace vsgrasp::runs
