// Runs one episode end to end: builds a fresh world from the scenario and the episode's draws, runs the
// chosen controller through the grasp phases, judges the hold, and writes the episode's logs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "runs/episode_result.h"
#include "runs/run_options.h"
#include "runs/scenario.h"

namespace vsgrasp::runs {

/// The controllers `--controller` accepts.
std::vector<std::string> available_controllers();

/// Throws ScenarioError for option combinations that cannot run (e.g. --predictor with the oracle).
void check_run_options(const RunOptions& options);

/// Runs episode `episode` with `seed`; writes trajectory.csv (and frames) into `episode_dir`.
/// Never throws for in-episode failures: they are outcomes (physics diverged, render failed, ...).
EpisodeResult run_episode(const Scenario& scenario, const RunOptions& options, int episode,
                          std::uint64_t seed, const std::filesystem::path& episode_dir);

}  // namespace vsgrasp::runs
