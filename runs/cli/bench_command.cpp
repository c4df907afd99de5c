#include "runs/cli/bench_command.h"

#include <memory>

#include "runs/batch/shard.h"
#include "runs/bench/run_bench.h"
#include "runs/cli/cli_checks.h"

namespace vsgrasp::runs {

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchRequest>();
  CLI::App* cmd = app.add_subcommand(
      "bench", "run a benchmark suite (e.g. assets/suites/v1.yaml) for each controller and write bench.json");
  cmd->add_option("suite", args->suite_file, "the suite file")->required()->check(kInputFile);
  cmd->add_option("--controllers", args->controllers,
                  "comma-separated NAME[:OPTION]..., options rule=paper|srv, weights=PATH, freeze, "
                  "predictor=none|kalman or a scenario override KEY=VALUE, e.g. "
                  "ibvs,ibvs:controller.variant=plain,firl:rule=paper")
      ->required()
      ->delimiter(',');
  cmd->add_option("--split", args->split, "the suite's split: dev (for tuning) or test (for reporting)")
      ->capture_default_str();
  cmd->add_option("--max-episodes", args->max_episodes,
                  "run at most N episodes a cell (a smoke run: bench.json says capped; 0: the split's)")
      ->check(CLI::Range(0, kMaxEpisodes));
  cmd->add_option("--out", args->out_dir, "the bench folder")->check(kNonEmpty);
  cmd->add_option(
         "--resume", args->resume_dir,
         "the folder of an interrupted bench of the same suite, split, controllers and cap: finished "
         "cells are kept, the interrupted one continues (starts the bench if the folder does not exist)")
      ->check(kNonEmpty);
  cmd->add_flag("--overwrite", args->overwrite, "replace an existing bench folder");
  cmd->add_option("--shard", args->shard,
                  "i/N: every cell's episodes i mod N (default: the Slurm array's task, else 0/1); combine "
                  "the shard folders with `vsgrasp merge OUT SHARD...`");
  cmd->add_option("--jobs", args->jobs, "worker processes, each with its own EGL context (0: one per core)")
      ->check(CLI::Range(0, kMaxJobs))
      ->capture_default_str();
  cmd->add_flag("--video", args->video, "also write every episode's eye.mp4 and overview.mp4 (ffmpeg)");
  cmd->add_flag("--quiet", args->quiet, "no progress lines");
  cmd->callback([args] {
    BenchRequest request = *args;
    if (request.shard.empty()) request.shard = to_string(shard_from_environment());
    run_bench(request);
  });
}

}  // namespace vsgrasp::runs
