// Shards: one run split over processes or cluster tasks. Shard i of N runs the episodes whose position in
// the run (0, 1, ... episodes-1) is i modulo N (round-robin, so slow and fast episodes spread evenly).
// Episode seeds depend only on (seed, index), so the shards together equal the unsharded run.
#pragma once

#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

namespace vsgrasp::runs {

struct Shard {
  int index = 0;
  int count = 1;
  bool operator==(const Shard&) const = default;
};

/// The most shards a run may have.
inline constexpr int kMaxShards = 100000;

/// "i/N" with 0 <= i < N <= kMaxShards. Throws ScenarioError naming the text and the form.
Shard parse_shard(const std::string& text);

/// The shard of a Slurm array task: i = SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN (MIN absent: 0),
/// N = SLURM_ARRAY_TASK_COUNT; 0/1 when those are not set. Throws ScenarioError on malformed values.
Shard shard_from_environment(const std::function<const char*(const char*)>& getenv = std::getenv);

/// The episode indices of `shard` of a run of `episodes` episodes starting at `first_episode`.
std::vector<int> shard_episodes(int first_episode, int episodes, const Shard& shard);

/// "i/N".
std::string to_string(const Shard& shard);

}  // namespace vsgrasp::runs
