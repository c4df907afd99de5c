#include "runs/bench/bench_scores.h"

#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

#include "common/build_info.h"
#include "common/statistics.h"
#include "runs/bench/bench_statistics.h"
#include "runs/scenario/seeding.h"

namespace vsgrasp::runs {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

/// One cell × controller: its episodes as results.jsonl holds them.
struct CellRun {
  std::vector<Json> results;
  std::vector<bool> successes;
};

CellRun read_cell_run(const fs::path& folder, int episodes) {
  std::ifstream in(folder / "results.jsonl");
  if (!in) throw std::runtime_error((folder / "results.jsonl").string() + ": missing (the cell has not run)");
  CellRun run;
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) run.results.push_back(Json::parse(line));
  if (static_cast<int>(run.results.size()) != episodes)
    throw std::runtime_error((folder / "results.jsonl").string() + ": holds " +
                             std::to_string(run.results.size()) + " episodes, the bench runs " +
                             std::to_string(episodes));
  for (const auto& r : run.results) run.successes.push_back(r.value("success", false));
  return run;
}

Json median_of(const std::vector<Json>& results, const char* key, bool successes_only) {
  std::vector<double> values;
  for (const auto& r : results)
    if ((!successes_only || r.value("success", false)) && r.contains(key) && r[key].is_number())
      values.push_back(r[key].get<double>());
  return values.empty() ? Json(nullptr) : Json(median_of_middle_two(values));
}

Json first_episode(const std::vector<Json>& results, bool success) {
  for (const auto& r : results)
    if (r.value("success", false) == success) return r["episode"];
  return nullptr;
}

Json cell_figures(const CellRun& run, const std::string& folder, const std::string& scenario_hash,
                  std::uint64_t seed) {
  const int n = static_cast<int>(run.successes.size());
  int k = 0;
  std::map<std::string, int> outcomes;
  for (std::size_t i = 0; i < run.results.size(); ++i) {
    k += run.successes[i];
    ++outcomes[run.results[i].value("outcome", std::string("?"))];
  }
  const WilsonInterval ci = wilson_interval(k, n);
  Json j;
  j["episodes"] = n;
  j["successes"] = k;
  j["success_rate"] = n ? static_cast<double>(k) / n : 0.0;
  j["wilson95"] = {ci.low, ci.high};
  j["outcomes"] = outcomes;
  j["median_time_to_grasp_s"] = median_of(run.results, "time_to_grasp_s", true);
  j["median_tracking_err_px"] = median_of(run.results, "median_tracking_err_px", false);
  j["run_folder"] = folder;
  j["scenario_hash"] = scenario_hash;
  j["seed"] = seed;
  j["examples"] = {{"success", first_episode(run.results, true)},
                   {"failure", first_episode(run.results, false)}};
  return j;
}

Json estimate_json(const Estimate& e) { return {{"mean", e.mean}, {"ci95", {e.low, e.high}}}; }

std::vector<double> profile_taus() {
  std::vector<double> taus;
  for (int k = 0; k <= 20; ++k) taus.push_back(k / 20.0);
  return taus;
}

Json pair_json(const BenchPlan& plan, std::size_t a, std::size_t b,
               const std::vector<CellOutcomes>& outcomes) {
  Json pair;
  pair["a"] = plan.controllers[a].label;
  pair["b"] = plan.controllers[b].label;
  Json cells = Json::object();
  for (std::size_t c = 0; c < plan.suite->cells.size(); ++c) {
    const auto& sa = outcomes[a][c];
    const auto& sb = outcomes[b][c];
    int a_only = 0, b_only = 0;
    for (std::size_t e = 0; e < sa.size(); ++e) a_only += sa[e] && !sb[e], b_only += sb[e] && !sa[e];
    const double n = static_cast<double>(sa.size());
    cells[plan.suite->cells[c].name] = {{"difference", n > 0 ? (a_only - b_only) / n : 0.0},
                                        {"a_only", a_only},
                                        {"b_only", b_only},
                                        {"mcnemar_p", mcnemar_exact_p(a_only, b_only)}};
  }
  pair["cells"] = cells;
  const PairedComparison paired =
      paired_bootstrap(outcomes[a], outcomes[b], kBootstrapResamples, kBootstrapSeed);
  pair["difference"] = estimate_json(paired.difference);
  pair["probability_of_improvement"] = estimate_json(paired.probability_of_improvement);
  return pair;
}

/// One controller's figures per cell, score, IQM and profile; its outcomes per cell into `per_cell`.
Json controller_json(const BenchPlan& plan, const BenchController& controller, const std::string& folder,
                     CellOutcomes& per_cell) {
  Json figures = Json::object();
  for (const auto& cell : plan.suite->cells) {
    const std::string run_folder = plan.run_folder(cell, controller);
    const CellRun run = read_cell_run(fs::path(folder) / run_folder, plan.episodes(cell));
    std::ifstream manifest(fs::path(folder) / run_folder / "manifest.json");
    const Json identity = manifest ? Json::parse(manifest).value("identity", Json::object()) : Json::object();
    figures[cell.name] = cell_figures(run, run_folder, identity.value("scenario_hash", std::string()),
                                      cell_seed(cell, *plan.split));
    per_cell.push_back(run.successes);
  }
  const Scores scores = bootstrap_scores(per_cell, kBootstrapResamples, kBootstrapSeed);
  Json c;
  c["score"] = estimate_json(scores.mean);
  c["iqm"] = estimate_json(scores.iqm);
  Json profile = Json::array();
  const std::vector<double> taus = profile_taus();
  const std::vector<double> fractions = performance_profile(cell_rates(per_cell), taus);
  for (std::size_t i = 0; i < taus.size(); ++i)
    profile.push_back({{"tau", taus[i]}, {"fraction", fractions[i]}});
  c["profile"] = profile;
  c["cells"] = figures;
  return c;
}

}  // namespace

int BenchPlan::episodes(const SuiteCell& cell) const {
  const int n = cell_episodes(cell, *split);
  return max_episodes > 0 ? std::min(n, max_episodes) : n;
}

std::string BenchPlan::run_folder(const SuiteCell& cell, const BenchController& controller) const {
  return "cells/" + cell.name + "/" + controller.folder;
}

Json bench_scores(const BenchPlan& plan, const std::string& folder) {
  const Suite& suite = *plan.suite;
  Json j;
  j["format"] = "vsgrasp-bench/1";
  j["suite"] = {{"name", suite.name}, {"version", suite.version}, {"hash", suite.hash}};
  j["split"] = plan.split->name;
  j["capped"] = plan.max_episodes > 0;
  j["max_episodes"] = plan.max_episodes > 0 ? Json(plan.max_episodes) : Json(nullptr);
  j["vsgrasp_version"] = tool_version();
  j["statistics"] = {{"confidence", 0.95},
                     {"bootstrap_resamples", kBootstrapResamples},
                     {"bootstrap_seed", kBootstrapSeed},
                     {"profile_thresholds", profile_taus()}};
  Json cells = Json::array();
  for (const auto& cell : suite.cells)
    cells.push_back({{"name", cell.name},
                     {"axis", cell.axis},
                     {"description", cell.description},
                     {"scenario", cell.scenario},
                     {"sets", cell.sets},
                     {"episodes", plan.episodes(cell)},
                     {"seed", cell_seed(cell, *plan.split)},
                     {"scenario_hash", cell.scenario_hash}});
  j["cells"] = cells;
  std::vector<CellOutcomes> outcomes;
  Json controllers = Json::object();
  for (const auto& controller : plan.controllers) {
    CellOutcomes per_cell;
    controllers[controller.label] = controller_json(plan, controller, folder, per_cell);
    outcomes.push_back(per_cell);
  }
  j["controllers"] = controllers;
  Json pairs = Json::array();
  for (std::size_t a = 0; a < plan.controllers.size(); ++a)
    for (std::size_t b = a + 1; b < plan.controllers.size(); ++b)
      pairs.push_back(pair_json(plan, a, b, outcomes));
  j["pairs"] = pairs;
  return j;
}

}  // namespace vsgrasp::runs
