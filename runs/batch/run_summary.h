// summary.json of a run: what was run (the header, the same for every shard of a run) and statistics
// over its results.jsonl lines. It holds nothing that depends on the machine, the number of jobs or the
// shards, so a merged or resumed run writes the same bytes as one uninterrupted process.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "common/statistics.h"
#include "runs/scenario/run_options.h"
#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {

/// The header: scenario name and file, controller and its options, base seed, first episode.
nlohmann::ordered_json summary_header(const Scenario& scenario, const RunOptions& options,
                                      std::uint64_t base_seed, int first_episode);

/// The header followed by the statistics of `results` (results.jsonl objects, episode order): success
/// rate with its Wilson 95 % interval, the outcome histogram, medians and quartiles of the time to grasp
/// and of the tracking error, simulated time.
nlohmann::ordered_json summarise(const nlohmann::ordered_json& header,
                                 const std::vector<nlohmann::ordered_json>& results);

}  // namespace vsgrasp::runs
