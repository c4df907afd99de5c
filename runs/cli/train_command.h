// `vsgrasp train`: FIRL training over a batch of episodes with one learner whose weights persist across
// them (docs/firl.md). Writes learning_curve.csv, results.jsonl, a checkpoint after every episode,
// weights.ckpt, fig6.png and summary.json (with provenance); --resume continues a killed training from its
// last checkpoint and ends with the same weights as an uninterrupted one.
#pragma once

#include <CLI/CLI.hpp>

namespace vsgrasp::runs {

/// Adds `train` (runs/fig6_command.h re-draws Fig. 6 from a learning_curve.csv).
void add_train_command(CLI::App& app);

}  // namespace vsgrasp::runs
