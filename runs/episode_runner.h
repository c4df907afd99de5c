// Runs one episode end to end: builds a fresh world from the scenario and the episode's draws, renders
// the eye-in-hand camera at the camera rate, runs perception and the chosen controller through the grasp
// phases, judges the hold, and writes the episode's logs (and frames).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "runs/episode_result.h"
#include "runs/firl_episode_controller.h"
#include "runs/run_options.h"
#include "runs/scenario.h"
#include "sim/render/renderer.h"

namespace vsgrasp::runs {

/// The controllers `--controller` accepts: "oracle" and the closed-loop ones of this build.
std::vector<std::string> available_controllers();

/// Throws ScenarioError for option combinations that cannot run.
void check_run_options(const RunOptions& options);

/// What episodes of one run share: the renderer (one EGL context per run) and the robot description.
struct EpisodeResources {
  render::Renderer* renderer = nullptr;
  std::string urdf_path;                // empty: assets/rvm2/rvm2.urdf
  const FirlResources* firl = nullptr;  // --controller firl: the weights its episodes start from
  /// Tests only: builds the closed-loop controller instead of the factory (e.g. a fake that misbehaves).
  std::function<std::unique_ptr<EpisodeController>()> controller_override;
};

/// Runs episode `episode` with `seed`; writes trajectory.csv (and frames/) into `episode_dir`.
/// In-episode failures are outcomes (physics diverged, render failed, ...), not exceptions.
EpisodeResult run_episode(const Scenario& scenario, const RunOptions& options,
                          const EpisodeResources& resources, int episode, std::uint64_t seed,
                          const std::filesystem::path& episode_dir);

}  // namespace vsgrasp::runs
