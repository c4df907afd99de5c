// One run folder from the shards of a run (`vsgrasp run --shard i/N`, or a Slurm array). It checks that the
// shards are the same run (identity: resolved-scenario hash, controller and options, seed, episode range,
// build), that every shard 0..N-1 is there once and every episode once, and writes OUT with the same
// results.jsonl and summary.json as the unsharded run.
#pragma once

#include <string>
#include <vector>

namespace vsgrasp::runs {

/// Throws ScenarioError naming the shard folder and the problem (nothing is written then).
void merge_shards(const std::string& out, const std::vector<std::string>& shard_dirs, bool overwrite);

}  // namespace vsgrasp::runs
