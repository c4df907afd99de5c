// One batch of `vsgrasp run` as a request: every flag of the command as a field, and the function that runs
// it (runs/cli/run_command.cpp) - the same run folder, whether it comes from the command line, a program
// that links the library, or the Python module.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runs/scenario/run_options.h"

namespace vsgrasp::runs {

/// One batch: what `vsgrasp run`'s flags say.
struct RunRequest {
  std::string scenario_file;      // "" = built-in
  std::vector<std::string> sets;  // --set KEY=VALUE
  std::string out_dir;
  std::string resume_dir;  // --resume DIR (the output folder)
  bool overwrite = false;
  int episodes = 10;
  int first_episode = 0;
  std::uint64_t seed = 1;
  std::string urdf_path;
  double speed_mps = -1;  // --speed-mps (sugar for --set motion.speed_mps=X); < 0: not given
  std::string shard;      // "i/N"; "" = 0/1 (the CLI fills in the Slurm array's shard)
  int jobs = 1;           // 0: one per usable core
  bool quiet = false;
  RunOptions options;
};

/// Runs or resumes the batch; returns its summary.json. Throws ScenarioError (exit 2) for bad input
/// before anything is written, std::runtime_error for runtime failures.
nlohmann::ordered_json run_batch(const RunRequest& request);

/// The flags of `vsgrasp run` (without the subcommand's name), parsed into a request as the command line
/// would; the shard defaults to the Slurm array's as there. Throws ScenarioError naming a bad flag or value.
RunRequest parse_run_request(const std::vector<std::string>& flags);

/// Every check run_batch makes before it writes anything (scenario, flags, weights, URDF, the episode
/// draws, and with `check_folder` the output folder's state), without writing; returns the resolved
/// scenario's hash. `vsgrasp sweep` checks all its points with it before the first one runs (the folders
/// of the points its shard runs: another shard may be writing the others).
std::string check_run_request(const RunRequest& request, bool check_folder);

}  // namespace vsgrasp::runs
