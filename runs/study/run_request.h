// One batch of episodes as a request: what `vsgrasp run`'s flags say, as typed fields. The same request,
// checked the same way, comes from the command line (runs/cli), a program that links the library, or the
// Python module; run_batch (runs/study/run_batch.h) runs it.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runs/scenario/run_options.h"

namespace vsgrasp::runs {

/// The ranges a request's numbers must lie in (the command line's flags check the same ones).
inline constexpr int kMaxEpisodes = 100000;
inline constexpr int kMaxFirstEpisode = 100000000;
inline constexpr int kMaxJobs = 256;
inline constexpr int kMaxFramesEvery = 1000000;
inline constexpr double kMaxSpeedMps = 0.2;

/// One batch.
struct RunRequest {
  std::string scenario_file;      // "" = the built-in scenario
  std::vector<std::string> sets;  // scenario overrides KEY=VALUE, in order
  std::string out_dir;            // "" = out/<scenario name>
  std::string resume_dir;         // the output folder of a run to continue ("" = none)
  bool overwrite = false;
  int episodes = 10;
  int first_episode = 0;
  std::uint64_t seed = 1;
  std::string urdf_path;  // "" = assets/rvm2/rvm2.urdf
  double speed_mps = -1;  // the cube speed (sugar for sets motion.speed_mps=X); < 0: not given
  std::string shard;      // "i/N"; "" = 0/1 (the command line fills in a Slurm array's shard)
  int jobs = 1;           // worker processes; 0: one per usable core
  bool quiet = false;     // no progress lines
  RunOptions options;
  nlohmann::ordered_json
      bench;                // a bench's run: its suite, cell and controller, for manifest.json; null: none
  std::string resume_hint;  // what an interrupted run's message says to do ("" = the run's own command)
};

/// Why `path` cannot be an input file ("" when it is a readable regular file). A folder, a FIFO (which would
/// block the read until someone writes it), a device or a socket is refused, so is a pipe such as
/// `<(cat x.yaml)`: input files are read more than once (content, then its hash).
std::string input_file_problem(const std::string& path);

/// Throw ScenarioError naming the field: a number outside [low, high]; a path that is given ("" is not)
/// but is not a readable regular file.
void check_field_range(const char* field, long long value, long long low, long long high);
void check_field_file(const char* field, const std::string& path);
/// Throws ScenarioError naming the field when `value` is not one of `allowed`.
void check_field_choice(const char* field, const std::string& value, const std::vector<std::string>& allowed);

/// The values of the predictor and of the FIRL learning rule (the learner's own names), which the
/// requests and the command line's flags both accept.
std::vector<std::string> predictor_choices();
std::vector<std::string> learning_rule_choices();

/// Checks every field on its own (ranges, names, files) and throws ScenarioError naming the field, its
/// value and what it may be. The command line's flags make the same checks first, with their own names.
void check_request_fields(const RunRequest& request);

}  // namespace vsgrasp::runs
