#include "runs/bench/bench_manifest.h"

#include <fstream>
#include <iomanip>
#include <iostream>

#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

Json read_bench_manifest(const fs::path& dir) {
  std::ifstream in(dir / "bench_manifest.json");
  const Json m = in ? Json::parse(in, nullptr, false) : Json();
  if (m.is_discarded() || !m.is_object() || !m.contains("identity") || !m["identity"].is_object())
    throw ScenarioError((dir / "bench_manifest.json").string() +
                        (in ? ": not a bench manifest (damaged?)" : ": missing: not a bench folder"));
  return m;
}

std::string identity_mismatch(const Json& found, const Json& wanted, const std::string& dir) {
  std::string out;
  for (const auto& [key, value] : wanted.items())
    if (!found.contains(key) || found[key] != value)
      out += "\n  " + key + ": " + (found.contains(key) ? found[key].dump() : "absent") + " in " + dir +
             ", " + value.dump() + " in this bench";
  return out;
}

void print_bench_scores(const Json& bench) {
  std::cerr << "vsgrasp: bench " << bench["suite"]["name"].get<std::string>() << " ("
            << bench["split"].get<std::string>() << (bench["capped"].get<bool>() ? ", CAPPED" : "") << ")\n";
  for (const auto& [label, c] : bench["controllers"].items())
    std::cerr << std::fixed << std::setprecision(3) << "  " << std::left << std::setw(28) << label
              << " score " << c["score"]["mean"].get<double>() << " [" << c["score"]["ci95"][0].get<double>()
              << ", " << c["score"]["ci95"][1].get<double>() << "]  IQM " << c["iqm"]["mean"].get<double>()
              << "\n"
              << std::defaultfloat << std::right;
}

}  // namespace vsgrasp::runs
