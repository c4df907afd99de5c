// Statistics of results.jsonl lines as summary.json writes them: null for no sample, quartiles by linear
// interpolation (common/statistics.h).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

namespace vsgrasp::runs {

/// Every numeric `key` of the results (null and absent are skipped), optionally of successes only.
std::vector<double> numbers_of(const std::vector<nlohmann::ordered_json>& results, const char* key,
                               bool successes_only = false);
/// The median, or null for an empty sample.
nlohmann::ordered_json median_json(const std::vector<double>& sample);
/// {"n", "q1", "median", "q3"}, or null for an empty sample.
nlohmann::ordered_json spread_json(const std::vector<double>& sample);

}  // namespace vsgrasp::runs
