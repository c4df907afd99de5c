#include "runs/bench/merge_bench.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <set>

#include "common/atomic_file.h"
#include "runs/batch/output_paths.h"
#include "runs/batch/run_manifest.h"
#include "runs/batch/shard.h"
#include "runs/bench/bench_manifest.h"
#include "runs/bench/bench_scores.h"
#include "runs/scenario/scenario_error.h"
#include "runs/study/merge_shards.h"

namespace vsgrasp::runs {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

struct Input {
  std::string dir;
  Json manifest;
  std::vector<std::string> labels() const { return manifest["identity"]["controllers"]; }
};

/// The merged bench's plan: the suite file read again (its hash checked against the folders'), the
/// controllers by label. Not copied: the plan points into the suite.
struct MergedBench {
  Suite suite;
  BenchPlan plan;
};

std::unique_ptr<MergedBench> merged_plan(const Input& first, const std::vector<std::string>& labels) {
  const Json& identity = first.manifest["identity"];
  const std::string suite_file = first.manifest["suite"].value("file", std::string());
  const std::string hash = identity["suite"].value("hash", std::string());
  auto m = std::make_unique<MergedBench>();
  m->suite = load_suite(suite_file);
  if (m->suite.hash != hash)
    throw ScenarioError("merge: " + suite_file + " has changed since " + first.dir + " ran (suite hash " +
                        m->suite.hash + ", the folder's " + hash + ")");
  m->plan.suite = &m->suite;
  m->plan.split = &find_split(m->suite, identity.value("split", std::string()));
  for (const auto& label : labels) m->plan.controllers.push_back(recorded_bench_controller(label));
  m->plan.max_episodes = identity.value("max_episodes", 0);
  return m;
}

/// Shards of one bench: identity equal but for the shard, shards 0..N-1 each once.
void check_shards(const std::vector<Input>& inputs) {
  const Json& identity = inputs.front().manifest["identity"];
  std::vector<bool> seen;
  for (const auto& in : inputs) {
    Json other = in.manifest["identity"];
    const Shard shard = parse_shard(other.value("shard", std::string("0/1")));
    other["shard"] = identity["shard"];
    const std::string differences = identity_mismatch(other, identity, inputs.front().dir);
    if (!differences.empty())
      throw ScenarioError("merge: " + in.dir + " is a shard of another bench than " + inputs.front().dir +
                          ":" + differences);
    seen.resize(shard.count, false);
    if (static_cast<int>(seen.size()) != shard.count || seen[shard.index])
      throw ScenarioError("merge: " + in.dir + " is shard " + to_string(shard) +
                          ", given twice or of another shard count");
    seen[shard.index] = true;
  }
  for (std::size_t k = 0; k < seen.size(); ++k)
    if (!seen[k])
      throw ScenarioError("merge: shard " + std::to_string(k) + "/" + std::to_string(seen.size()) +
                          " is missing");
}

/// Finished benches of one suite, split and cap, each controller in one of them only.
void check_joinable(const std::vector<Input>& inputs) {
  Json identity = inputs.front().manifest["identity"];
  identity.erase("controllers");
  std::set<std::string> labels, folders;
  for (const auto& in : inputs) {
    const std::string differences = identity_mismatch(in.manifest["identity"], identity, inputs.front().dir);
    if (!differences.empty())
      throw ScenarioError("merge: " + in.dir + " is a bench of another suite, split or cap than " +
                          inputs.front().dir + ":" + differences);
    if (!fs::exists(fs::path(in.dir) / "bench.json"))
      throw ScenarioError("merge: " + in.dir +
                          " has no bench.json: the bench is unfinished (finish it with `vsgrasp bench ... "
                          "--resume " +
                          in.dir + "`)");
    for (const auto& label : in.labels())
      if (!labels.insert(label).second || !folders.insert(recorded_bench_controller(label).folder).second)
        throw ScenarioError("merge: controller '" + label + "' of " + in.dir +
                            " is in another of the benches too: join benches of different controllers, "
                            "or merge the shards of one bench");
  }
}

/// A run folder brought over unchanged: hard links where the file system allows, else a copy.
void bring_run_folder(const fs::path& from, const fs::path& to) {
  fs::create_directories(to.parent_path());
  std::error_code linked;
  fs::copy(from, to, fs::copy_options::recursive | fs::copy_options::create_hard_links, linked);
  if (!linked) return;
  fs::remove_all(to);
  fs::copy(from, to, fs::copy_options::recursive);
}

Json read_timing(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "timing.json");
  return in ? Json::parse(in, nullptr, false) : Json(nullptr);
}

/// The run folders, manifest and timing of the merged bench, written into `staging`.
void write_runs(const std::vector<Input>& inputs, const MergedBench& m, bool join, const fs::path& staging) {
  Json timing = Json::array();
  for (const auto& in : inputs) timing.push_back({{"dir", in.dir}, {"timing", read_timing(in.dir)}});
  Json manifest = inputs.front().manifest;
  for (const auto& cell : m.suite.cells)
    for (const auto& controller : m.plan.controllers) {
      const std::string run = m.plan.run_folder(cell, controller);
      if (join) {
        for (const auto& in : inputs)
          for (const auto& label : in.labels())
            if (label == controller.label) bring_run_folder(fs::path(in.dir) / run, staging / run);
        continue;
      }
      std::vector<std::string> parts;
      for (const auto& in : inputs) parts.push_back((fs::path(in.dir) / run).string());
      fs::create_directories((staging / run).parent_path());
      merge_shards((staging / run).string(), parts, false);
    }
  if (join) {
    Json labels = Json::array(), from = Json::array();
    for (const auto& c : m.plan.controllers) labels.push_back(c.label);
    for (const auto& in : inputs)
      from.push_back({{"dir", in.dir},
                      {"controllers", in.manifest["identity"]["controllers"]},
                      {"vsgrasp_version", in.manifest.value("vsgrasp_version", std::string())},
                      {"command_line", in.manifest.value("command_line", std::string())},
                      {"start_time", in.manifest.value("start_time", std::string())}});
    manifest["identity"]["controllers"] = labels;
    manifest["controllers"] = labels;
    manifest["joined_from"] = from;
  } else {
    manifest["identity"]["shard"] = "0/1";
    manifest["shard"] = "0/1";
    Json dirs = Json::array();
    for (const auto& in : inputs) dirs.push_back(in.dir);
    manifest["merged_from"] = dirs;
  }
  manifest["merged_at"] = utc_now();
  write_file_atomically(staging / "bench_manifest.json", manifest.dump(2) + "\n");
  write_file_atomically(staging / "timing.json", Json{{join ? "joined" : "shards", timing}}.dump(2) + "\n");
}

}  // namespace

void merge_bench(const std::string& out_text, const std::vector<std::string>& dirs, bool overwrite) {
  const std::string out = output_folder_path(out_text, "merge OUT").string();
  std::vector<Input> inputs;
  for (const auto& d : dirs) inputs.push_back({d, read_bench_manifest(d)});
  bool join = inputs.size() > 1;
  for (const auto& in : inputs) join = join && in.manifest["identity"].value("shard", "0/1") == "0/1";
  join ? check_joinable(inputs) : check_shards(inputs);
  std::vector<std::string> labels;
  for (const auto& in : inputs)
    for (const auto& label : in.labels())
      if (join || &in == &inputs.front()) labels.push_back(label);
  const std::unique_ptr<MergedBench> m = merged_plan(inputs.front(), labels);
  if (fs::exists(out) && !overwrite)
    throw ScenarioError("merge: " + out + " exists; --overwrite replaces it");
  const fs::path staging = out + ".partial";
  fs::remove_all(staging);
  try {
    write_runs(inputs, *m, join, staging);
    const Json bench = bench_scores(m->plan, staging.string());
    write_file_atomically(staging / "bench.json", bench.dump(2) + "\n");
    fs::remove_all(out);
    fs::rename(staging, out);
    print_bench_scores(bench);
  } catch (...) {
    fs::remove_all(staging);
    throw;
  }
  std::cerr << "vsgrasp: " << (join ? "joined " : "merged ") << dirs.size()
            << (join ? " benches (" + std::to_string(labels.size()) + " controllers)" : " bench shards")
            << " -> " << out << "\n";
}

}  // namespace vsgrasp::runs
