// summary.json of a run: what was run (the header, the same for every shard of a run) and statistics
// over its results.jsonl lines. It holds nothing that depends on the machine, the number of jobs or the
// shards, so a merged or resumed run writes the same bytes as one uninterrupted process.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "runs/run_options.h"
#include "runs/scenario.h"

namespace vsgrasp::runs {

struct WilsonInterval {
  double low = 0, high = 1;
};
/// Wilson score interval of a binomial proportion (z = 1.96: 95 %); [0, 1] for n = 0.
WilsonInterval wilson_interval(int successes, int n, double z = 1.959963984540054);

struct Quartiles {
  double q1 = 0, median = 0, q3 = 0;
};
/// Quartiles with linear interpolation between order statistics (numpy's default, "type 7").
/// Requires a non-empty sample.
Quartiles quartiles(std::vector<double> sample);

/// The header: scenario name and file, controller and its options, base seed, first episode.
nlohmann::ordered_json summary_header(const Scenario& scenario, const RunOptions& options,
                                      std::uint64_t base_seed, int first_episode);

/// The header followed by the statistics of `results` (results.jsonl objects, episode order): success
/// rate with its Wilson 95 % interval, the outcome histogram, medians and quartiles of the time to grasp
/// and of the tracking error, simulated time.
nlohmann::ordered_json summarise(const nlohmann::ordered_json& header,
                                 const std::vector<nlohmann::ordered_json>& results);

}  // namespace vsgrasp::runs
