#include "runs/cli/merge_command.h"

#include <CLI/CLI.hpp>
#include <memory>

#include "runs/bench/merge_bench.h"
#include "runs/bench/run_bench.h"
#include "runs/scenario/scenario_error.h"
#include "runs/study/merge_shards.h"

namespace vsgrasp::runs {

void add_merge_command(CLI::App& app) {
  struct Args {
    std::string out;
    std::vector<std::string> shards;
    bool overwrite = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "merge",
      "merge the shard folders of one run (or of one bench) into one run (bench) folder, or join "
      "finished benches of one suite with different controllers into one bench");
  cmd->add_option("out", args->out, "output folder")->required();
  cmd->add_option("shards", args->shards,
                  "the shard folders (vsgrasp run/bench --shard i/N), or the bench folders to join")
      ->required();
  cmd->add_flag("--overwrite", args->overwrite, "replace an existing output folder");
  cmd->callback([args] {
    int benches = 0;
    for (const auto& s : args->shards) benches += is_bench_folder(s);
    if (benches == 0) return merge_shards(args->out, args->shards, args->overwrite);
    if (benches != static_cast<int>(args->shards.size()))
      throw ScenarioError("merge: give the shards of one run or of one bench, not both (" +
                          std::to_string(benches) + " of " + std::to_string(args->shards.size()) +
                          " folders hold bench_manifest.json)");
    merge_bench(args->out, args->shards, args->overwrite);
  });
}

}  // namespace vsgrasp::runs
