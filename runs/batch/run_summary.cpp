#include "runs/batch/run_summary.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "runs/controllers/controller_registry.h"
#include "runs/report/summary_statistics.h"

namespace vsgrasp::runs {

using Json = nlohmann::ordered_json;

Json summary_header(const Scenario& scenario, const RunOptions& options, std::uint64_t base_seed,
                    int first_episode) {
  Json j;
  j["scenario"] = scenario.name;
  j["scenario_file"] = scenario.file;
  j["controller"] = options.controller;
  const ControllerKind& kind = controller_kind(options.controller);
  if (kind.uses_predictor) j["predictor"] = options.predictor;
  if (kind.add_summary_header) kind.add_summary_header(scenario, options, j);
  j["base_seed"] = base_seed;
  j["first_episode"] = first_episode;
  return j;
}

Json summarise(const Json& header, const std::vector<Json>& results) {
  int successes = 0;
  double sim_s = 0;
  std::map<std::string, int> outcomes;
  for (const auto& r : results) {
    successes += r.value("success", false);
    sim_s += r.value("sim_time_s", 0.0);
    ++outcomes[r.value("outcome", std::string("?"))];
  }
  const int n = static_cast<int>(results.size());
  const WilsonInterval ci = wilson_interval(successes, n);
  Json j = header;
  j["episodes"] = n;
  j["successes"] = successes;
  j["success_rate"] = n ? static_cast<double>(successes) / n : 0.0;
  j["success_rate_wilson95"] = {{"low", ci.low}, {"high", ci.high}};
  j["outcomes"] = outcomes;
  // what ran: draws per accepted episode (workspace.boundary redraw rejects paths) and the headings
  const auto draws = numbers_of(results, "draws");
  if (!draws.empty()) {
    double sum = 0, most = 0;
    for (const double d : draws) sum += d, most = std::max(most, d);
    j["draws_per_episode"] = {{"mean", sum / draws.size()}, {"max", most}};
  }
  const auto headings = numbers_of(results, "heading_rad");
  if (!headings.empty()) {
    std::vector<int> counts(12, 0);
    for (const double h : headings) {
      const double deg = std::fmod(std::fmod(h * 180.0 / std::numbers::pi, 360.0) + 360.0, 360.0);
      ++counts[std::min(11, static_cast<int>(deg / 30.0))];
    }
    j["heading_deg_histogram"] = {{"bin_deg", 30}, {"counts", counts}};
  }
  const auto grasp_times = numbers_of(results, "time_to_grasp_s", true);
  j["median_time_to_grasp_s"] = median_json(grasp_times);
  j["time_to_grasp_s"] = spread_json(grasp_times);
  // the kind's own figures (a folder of a kind this build lacks gets the common ones only)
  if (const ControllerKind* kind = find_controller_kind(header.value("controller", std::string())))
    if (kind->add_summary) kind->add_summary(results, j);
  j["sim_time_s"] = sim_s;
  return j;
}

}  // namespace vsgrasp::runs
