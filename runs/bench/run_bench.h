// Runs a bench (docs/bench.md): every cell of one split of a suite for every controller, one run folder a
// cell × controller through run_batch, then bench.json. A bench folder can be resumed (finished cells are
// kept, an interrupted one continues) and split into shards (merged by runs/bench/merge_bench.h).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vsgrasp::runs {

struct BenchRequest {
  std::string suite_file;
  std::vector<std::string> controllers;  // NAME[:OPTION]... (runs/bench/bench_controller.h)
  std::string split = "test";
  int max_episodes = 0;    // a cap on every cell's episodes (a smoke run, labelled capped); 0: none
  std::string out_dir;     // the bench folder
  std::string resume_dir;  // the bench folder to continue ("" = none)
  bool overwrite = false;
  std::string shard;  // "i/N": every cell's episodes i mod N; "" = 0/1
  int jobs = 1;       // worker processes per run; 0: one per usable core
  bool video = false;
  bool quiet = false;  // no progress lines
};

struct BenchResult {
  nlohmann::ordered_json bench;  // bench.json (null for one shard of several: the merge writes it)
  std::string folder;
};

/// Throws ScenarioError (exit 2) for bad input before anything is written, std::runtime_error for a
/// failure while running (finished cells are kept; the message says how to resume).
BenchResult run_bench(const BenchRequest& request);

/// Every check run_bench makes before it writes anything; returns the suite hash.
std::string check_bench_request(const BenchRequest& request);

/// Whether `dir` is a bench folder (it holds bench_manifest.json).
bool is_bench_folder(const std::string& dir);

}  // namespace vsgrasp::runs
