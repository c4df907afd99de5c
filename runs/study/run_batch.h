// Runs one batch (runs/study/run_request.h) into its run folder: manifest.json, results.jsonl,
// summary.json, timing.json and the per-episode logs, over `jobs` worker processes, one shard of a run, or
// the rest of an interrupted run (docs/runs.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "runs/study/run_request.h"

namespace vsgrasp::runs {

/// What a finished batch gives back.
struct BatchResult {
  nlohmann::ordered_json summary;  // summary.json
  std::string folder;              // the run folder, under its final name
};

/// Runs or resumes the batch. Throws ScenarioError (exit 2) for bad input before anything is written,
/// std::runtime_error for runtime failures (what is finished is kept; the message says how to resume).
BatchResult run_batch(const RunRequest& request);

/// Every check run_batch makes before it writes anything (fields, scenario, weights, URDF, the episode
/// draws, and with `check_folder` the output folder's state), without writing; returns the resolved
/// scenario's hash. `vsgrasp sweep` checks all its points with it before the first one runs (the folders
/// of the points its shard runs: another shard may be writing the others).
std::string check_run_request(const RunRequest& request, bool check_folder);

}  // namespace vsgrasp::runs
