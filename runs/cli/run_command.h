// `vsgrasp run`: runs a batch of episodes (over --jobs worker processes, one --shard of a run, or the
// rest of an interrupted run with --resume) and writes manifest.json, results.jsonl, summary.json,
// timing.json and the per-episode logs (runs/study/run_batch.h). `vsgrasp sweep` shares its flags.
#pragma once

#include <CLI/CLI.hpp>

#include "runs/study/run_request.h"

namespace vsgrasp::runs {

/// The flags `run` and `sweep` share (scenario, episodes, seed, jobs, controller options, ...).
void add_run_flags(CLI::App* cmd, RunRequest* request);

void add_run_command(CLI::App& app);

}  // namespace vsgrasp::runs
