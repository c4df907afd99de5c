#include "runs/report/summary_statistics.h"

#include "common/statistics.h"

namespace vsgrasp::runs {

using Json = nlohmann::ordered_json;

std::vector<double> numbers_of(const std::vector<Json>& results, const char* key, bool successes_only) {
  std::vector<double> out;
  for (const auto& r : results) {
    if (successes_only && !r.value("success", false)) continue;
    if (r.contains(key) && r[key].is_number()) out.push_back(r[key].get<double>());
  }
  return out;
}

Json median_json(const std::vector<double>& v) { return v.empty() ? Json() : Json(quartiles(v).median); }

Json spread_json(const std::vector<double>& v) {
  if (v.empty()) return Json();
  const Quartiles q = quartiles(v);
  return {{"n", v.size()}, {"q1", q.q1}, {"median", q.median}, {"q3", q.q3}};
}

}  // namespace vsgrasp::runs
