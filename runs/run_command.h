// `vsgrasp run`: runs a batch of episodes and writes results.jsonl, summary.json and per-episode logs.
#pragma once

#include <CLI/CLI.hpp>

namespace vsgrasp::runs {

void add_run_command(CLI::App& app);

}  // namespace vsgrasp::runs
