// `vsgrasp merge OUT SHARD_DIR...`: one run folder from the shards of a run (runs/study/merge_shards.h).
#pragma once

namespace CLI {
class App;
}

namespace vsgrasp::runs {

void add_merge_command(CLI::App& app);

}  // namespace vsgrasp::runs
