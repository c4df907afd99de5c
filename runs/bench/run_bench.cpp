#include "runs/bench/run_bench.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "common/atomic_file.h"
#include "common/build_info.h"
#include "common/provenance.h"
#include "runs/batch/output_paths.h"
#include "runs/batch/run_manifest.h"
#include "runs/batch/shard.h"
#include "runs/bench/bench_manifest.h"
#include "runs/bench/bench_scores.h"
#include "runs/study/run_batch.h"

namespace vsgrasp::runs {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

/// A bench with every input checked; nothing is written yet. Not copied: the plan points into the suite.
struct PreparedBench {
  Suite suite;
  BenchPlan plan;
  Shard shard;
  std::string out;
  Json identity;
  std::vector<RunRequest> runs;  // cell-major: every controller of a cell, then the next cell
};

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos)
      return line.substr(line.find(':') + 2);
  return "unknown";
}

RunRequest cell_request(const PreparedBench& b, const SuiteCell& cell, const BenchController& controller,
                        const BenchRequest& request) {
  RunRequest r;
  r.scenario_file = cell.scenario_path;
  r.sets = cell.sets;
  r.sets.insert(r.sets.end(), controller.sets.begin(), controller.sets.end());
  r.out_dir = (fs::path(b.out) / b.plan.run_folder(cell, controller)).string();
  r.episodes = b.plan.episodes(cell);
  r.seed = cell_seed(cell, *b.plan.split);
  r.shard = request.shard;
  r.jobs = request.jobs;
  r.quiet = true;
  r.options = controller.options;
  r.options.fig7 = true;  // the report's first and last frame of each episode
  r.options.video = request.video;
  r.resume_hint = "finish the bench with the same `vsgrasp bench` command plus --resume " + b.out;
  r.bench = {{"suite", {{"name", b.suite.name}, {"version", b.suite.version}, {"hash", b.suite.hash}}},
             {"split", b.plan.split->name},
             {"cell", cell.name},
             {"controller", controller.label}};
  return r;
}

std::unique_ptr<PreparedBench> prepare(const BenchRequest& request) {
  check_field_range("jobs", request.jobs, 0, kMaxJobs);
  check_field_range("max_episodes", request.max_episodes, 0, kMaxEpisodes);
  if (request.out_dir.empty() && request.resume_dir.empty())
    throw ScenarioError("bench: give the bench folder with --out DIR (or --resume DIR to continue one)");
  auto b = std::make_unique<PreparedBench>();
  b->suite = load_suite(request.suite_file);
  b->plan.suite = &b->suite;
  b->plan.split = &find_split(b->suite, request.split);
  b->plan.controllers = parse_bench_controllers(request.controllers);
  b->plan.max_episodes = request.max_episodes;
  b->shard = request.shard.empty() ? Shard{} : parse_shard(request.shard);
  const std::string resume =
      request.resume_dir.empty() ? "" : output_folder_path(request.resume_dir, "--resume").string();
  const std::string out =
      request.out_dir.empty() ? "" : output_folder_path(request.out_dir, "--out").string();
  if (!resume.empty() && !out.empty() && resume != out)
    throw ScenarioError("--resume " + request.resume_dir + " and --out " + request.out_dir +
                        " name different folders: --resume DIR is the bench folder; drop --out");
  b->out = resume.empty() ? out : resume;
  Json labels = Json::array();
  for (const auto& c : b->plan.controllers) labels.push_back(c.label);
  b->identity = {{"suite", {{"name", b->suite.name}, {"version", b->suite.version}, {"hash", b->suite.hash}}},
                 {"split", b->plan.split->name},
                 {"controllers", labels},
                 {"max_episodes", request.max_episodes},
                 {"shard", to_string(b->shard)}};
  for (const auto& cell : b->suite.cells)
    for (const auto& controller : b->plan.controllers) {
      b->runs.push_back(cell_request(*b, cell, controller, request));
      try {
        check_run_request(b->runs.back(), false);
      } catch (const ScenarioError& e) {
        throw ScenarioError(b->suite.file + ": cell '" + cell.name + "' with controller '" +
                            controller.label + "': " + e.what());
      }
    }
  return b;
}

Json new_manifest(const PreparedBench& b) {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  Json m;
  m["format"] = "vsgrasp-bench-manifest/1";
  m["identity"] = b.identity;
  m["suite"] = {
      {"name", b.suite.name}, {"version", b.suite.version}, {"hash", b.suite.hash}, {"file", b.suite.file}};
  m["split"] = b.plan.split->name;
  m["controllers"] = b.identity["controllers"];
  m["max_episodes"] = b.plan.max_episodes > 0 ? Json(b.plan.max_episodes) : Json(nullptr);
  m["shard"] = to_string(b.shard);
  m["vsgrasp_version"] = tool_version();
  m["command_line"] = remembered_command_line();
  m["start_time"] = utc_now();
  m["host"] = host;
  m["cpu"] = cpu_model();
  return m;
}

/// Creates the bench folder, or checks a resumed one is this bench; writes bench_manifest.json.
void open_bench_folder(const PreparedBench& b, const BenchRequest& request) {
  const fs::path dir = b.out;
  if (!request.resume_dir.empty() && fs::exists(dir)) {  // --resume of no folder starts the bench
    Json m = read_bench_manifest(dir);
    const std::string differences = identity_mismatch(m["identity"], b.identity, b.out);
    if (!differences.empty())
      throw ScenarioError(
          "--resume " + b.out + ": the folder holds another bench:" + differences +
          "\n  resume it with its own suite, split, --controllers and --max-episodes, or give "
          "another --out");
    if (!m.contains("resumes") || !m["resumes"].is_array()) m["resumes"] = Json::array();
    m["resumes"].push_back({{"start_time", utc_now()}, {"command_line", remembered_command_line()}});
    write_file_atomically(dir / "bench_manifest.json", m.dump(2) + "\n");
    return;
  }
  if (fs::exists(dir)) {
    if (!request.overwrite)
      throw ScenarioError("--out " + b.out + ": exists; --resume " + b.out +
                          " continues it, --overwrite replaces it");
    if (!fs::exists(dir / "bench_manifest.json") && !fs::is_empty(dir))
      throw ScenarioError("--overwrite " + b.out +
                          ": the folder is not a bench folder (no bench_manifest.json); remove it yourself");
    fs::remove_all(dir);
  }
  fs::create_directories(dir);
  write_file_atomically(dir / "bench_manifest.json", new_manifest(b).dump(2) + "\n");
}

}  // namespace

std::string check_bench_request(const BenchRequest& request) { return prepare(request)->suite.hash; }

bool is_bench_folder(const std::string& dir) { return fs::exists(fs::path(dir) / "bench_manifest.json"); }

BenchResult run_bench(const BenchRequest& request) {
  const std::unique_ptr<PreparedBench> b = prepare(request);
  open_bench_folder(*b, request);
  Json timing = {{"wall_s", 0.0}, {"controllers", Json::object()}};
  const auto start = std::chrono::steady_clock::now();
  const std::size_t per_cell = b->plan.controllers.size();
  for (std::size_t i = 0; i < b->runs.size(); ++i) {
    RunRequest run = b->runs[i];
    const SuiteCell& cell = b->suite.cells[i / per_cell];
    const BenchController& controller = b->plan.controllers[i % per_cell];
    if (fs::exists(run.out_dir) || fs::exists(run.out_dir + ".partial")) run.resume_dir = run.out_dir;
    const auto t0 = std::chrono::steady_clock::now();
    const BatchResult done = run_batch(run);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    Json& per = timing["controllers"][controller.label];
    if (per.is_null()) per = {{"wall_s", 0.0}, {"cells", Json::object()}};
    per["wall_s"] = per["wall_s"].get<double>() + wall;
    per["cells"][cell.name] = wall;
    if (!request.quiet)
      std::cerr << "[bench] " << i + 1 << "/" << b->runs.size() << " " << cell.name << " x "
                << controller.label << ": " << done.summary.value("successes", 0) << "/"
                << done.summary.value("episodes", 0) << std::fixed << std::setprecision(1) << " (" << wall
                << " s)" << std::defaultfloat << "\n";
  }
  timing["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  timing["jobs"] = request.jobs;
  write_file_atomically(fs::path(b->out) / "timing.json", timing.dump(2) + "\n");
  if (b->shard.count > 1) {
    std::cerr << "vsgrasp: bench shard " << to_string(b->shard) << " finished -> " << b->out
              << " (vsgrasp merge OUT with every shard's folder writes bench.json)\n";
    return {nullptr, b->out};
  }
  const Json bench = bench_scores(b->plan, b->out);
  write_file_atomically(fs::path(b->out) / "bench.json", bench.dump(2) + "\n");
  print_bench_scores(bench);
  std::cerr << "vsgrasp: bench.json -> " << b->out << "\n";
  return {bench, b->out};
}

}  // namespace vsgrasp::runs
