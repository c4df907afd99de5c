#include "runs/batch/shard.h"

#include <charconv>

#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace {

bool parse_int(const std::string& text, long long& out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end && !text.empty();
}

Shard checked(long long i, long long n, const std::string& what) {
  if (n < 1 || n > kMaxShards || i < 0 || i >= n) {
    throw ScenarioError(what + ": shard index must be in [0, N) and N in [1, " + std::to_string(kMaxShards) +
                        "] (e.g. --shard 0/4)");
  }
  return {static_cast<int>(i), static_cast<int>(n)};
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  long long i = 0, n = 0;
  if (slash == std::string::npos || !parse_int(text.substr(0, slash), i) ||
      !parse_int(text.substr(slash + 1), n)) {
    throw ScenarioError("--shard '" + text +
                        "': expected i/N, e.g. --shard 0/4 for the first of four shards");
  }
  return checked(i, n, "--shard '" + text + "'");
}

Shard shard_from_environment(const std::function<const char*(const char*)>& getenv) {
  const char* id = getenv("SLURM_ARRAY_TASK_ID");
  const char* count = getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !count) return {};
  const char* min = getenv("SLURM_ARRAY_TASK_MIN");
  const char* max = getenv("SLURM_ARRAY_TASK_MAX");
  const char* step = getenv("SLURM_ARRAY_TASK_STEP");
  long long i = 0, n = 0, lo = 0, hi = 0, st = 1;
  std::string what = std::string("SLURM_ARRAY_TASK_ID=") + id + ", SLURM_ARRAY_TASK_COUNT=" + count;
  if (min) what += std::string(", SLURM_ARRAY_TASK_MIN=") + min;
  if (max) what += std::string(", SLURM_ARRAY_TASK_MAX=") + max;
  if (step) what += std::string(", SLURM_ARRAY_TASK_STEP=") + step;
  if (!parse_int(id, i) || !parse_int(count, n) || (min && !parse_int(min, lo)) ||
      (max && !parse_int(max, hi)) || (step && !parse_int(step, st))) {
    throw ScenarioError(what + ": not whole numbers; unset them or pass --shard i/N");
  }
  const std::string unsupported =
      " (an array with gaps or a step, e.g. --array=1,5 or --array=0-6:2, is not supported: use "
      "--array=0-<N-1>, or pass --shard i/N)";
  // every task of an array with gaps or a step would otherwise run a wrong shard, found only at the merge
  if (st != 1 || (min && max && hi - lo + 1 != n)) throw ScenarioError(what + unsupported);
  return checked(i - lo, n, what + unsupported);
}

std::vector<int> shard_episodes(int first_episode, int episodes, const Shard& shard) {
  std::vector<int> out;
  for (int k = shard.index; k < episodes; k += shard.count) out.push_back(first_episode + k);
  return out;
}

std::string to_string(const Shard& shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count);
}

}  // namespace vsgrasp::runs
