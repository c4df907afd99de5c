#include "runs/cli/merge_command.h"

#include <CLI/CLI.hpp>
#include <memory>

#include "runs/study/merge_shards.h"

namespace vsgrasp::runs {

void add_merge_command(CLI::App& app) {
  struct Args {
    std::string out;
    std::vector<std::string> shards;
    bool overwrite = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("merge", "merge the shard folders of one run into one run folder");
  cmd->add_option("out", args->out, "output folder")->required();
  cmd->add_option("shards", args->shards, "the shard folders (vsgrasp run --shard i/N)")->required();
  cmd->add_flag("--overwrite", args->overwrite, "replace an existing output folder");
  cmd->callback([args] { merge_shards(args->out, args->shards, args->overwrite); });
}

}  // namespace vsgrasp::runs
