// bench.json (docs/bench.md): from the finished run folders of a bench, the per-cell figures of every
// controller, its score with intervals, its performance profile, and the paired comparisons. It reads only
// results.jsonl, so the same episodes give the same bytes whatever the jobs, shards or resumes.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runs/bench/bench_controller.h"
#include "runs/bench/suite.h"

namespace vsgrasp::runs {

inline constexpr int kBootstrapResamples = 2000;
inline constexpr std::uint64_t kBootstrapSeed = 1;

/// What a bench ran: the suite, one split, the controllers, the episode cap (0: none).
struct BenchPlan {
  const Suite* suite = nullptr;
  const SuiteSplit* split = nullptr;
  std::vector<BenchController> controllers;
  int max_episodes = 0;

  /// The episodes of a cell in this bench (the split's, capped).
  int episodes(const SuiteCell& cell) const;
  /// The run folder of a cell × controller, relative to the bench folder.
  std::string run_folder(const SuiteCell& cell, const BenchController& controller) const;
};

/// bench.json of the bench folder `folder`. Throws std::runtime_error naming a run folder whose
/// results.jsonl is missing or holds other episodes than the plan's.
nlohmann::ordered_json bench_scores(const BenchPlan& plan, const std::string& folder);

}  // namespace vsgrasp::runs
