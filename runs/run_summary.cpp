#include "runs/run_summary.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "runs/firl_settings.h"

namespace vsgrasp::runs {
namespace {

using Json = nlohmann::ordered_json;

/// Every numeric `key` of the results (null and absent are skipped), optionally of successes only.
std::vector<double> numbers(const std::vector<Json>& results, const char* key, bool successes_only = false) {
  std::vector<double> out;
  for (const auto& r : results) {
    if (successes_only && !r.value("success", false)) continue;
    if (r.contains(key) && r[key].is_number()) out.push_back(r[key].get<double>());
  }
  return out;
}

Json median_of(const std::vector<double>& v) { return v.empty() ? Json() : Json(quartiles(v).median); }

Json spread_of(const std::vector<double>& v) {
  if (v.empty()) return Json();
  const Quartiles q = quartiles(v);
  return {{"n", v.size()}, {"q1", q.q1}, {"median", q.median}, {"q3", q.q3}};
}

}  // namespace

WilsonInterval wilson_interval(int successes, int n, double z) {
  if (n <= 0) return {};
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

Quartiles quartiles(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    const double h = q * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  return {at(0.25), at(0.5), at(0.75)};
}

Json summary_header(const Scenario& scenario, const RunOptions& options, std::uint64_t base_seed,
                    int first_episode) {
  Json j;
  j["scenario"] = scenario.name;
  j["scenario_file"] = scenario.file;
  j["controller"] = options.controller;
  if (options.controller != "oracle") j["predictor"] = options.predictor;
  if (options.controller == "firl") {
    const std::string rule = firl_rule(scenario, options);
    j["rule"] = rule;
    j["weights"] = firl_weights_path(scenario, options);
    j["frozen"] = options.freeze;
  }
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
  const auto draws = numbers(results, "draws");
  if (!draws.empty()) {
    double sum = 0, most = 0;
    for (const double d : draws) sum += d, most = std::max(most, d);
    j["draws_per_episode"] = {{"mean", sum / draws.size()}, {"max", most}};
  }
  const auto headings = numbers(results, "heading_rad");
  if (!headings.empty()) {
    std::vector<int> counts(12, 0);
    for (const double h : headings) {
      const double deg = std::fmod(std::fmod(h * 180.0 / std::numbers::pi, 360.0) + 360.0, 360.0);
      ++counts[std::min(11, static_cast<int>(deg / 30.0))];
    }
    j["heading_deg_histogram"] = {{"bin_deg", 30}, {"counts", counts}};
  }
  const auto grasp_times = numbers(results, "time_to_grasp_s", true);
  j["median_time_to_grasp_s"] = median_of(grasp_times);
  j["time_to_grasp_s"] = spread_of(grasp_times);
  if (header.value("controller", std::string()) != "oracle") {
    // closed-loop controllers: over the episodes that reached the descent / tracked
    const auto tracking = numbers(results, "median_tracking_err_px");
    j["median_final_image_err_px"] = median_of(numbers(results, "final_image_err_px"));
    j["median_tracking_err_px"] = median_of(tracking);
    j["tracking_err_px"] = spread_of(tracking);
    const auto servo_err = numbers(results, "mean_servo_err_px");
    double sum = 0;
    for (const double e : servo_err) sum += e;
    j["mean_servo_err_px"] = servo_err.empty() ? Json() : Json(sum / servo_err.size());
  }
  if (header.value("controller", std::string()) == "firl") {
    std::vector<double> shares;
    for (const auto& r : results)
      if (r.contains("net_share") && r.value("servo_frames", 0) > 0)
        shares.push_back(r["net_share"].get<double>());
    j["median_net_share"] = median_of(shares);
  }
  j["sim_time_s"] = sim_s;
  return j;
}

}  // namespace vsgrasp::runs
