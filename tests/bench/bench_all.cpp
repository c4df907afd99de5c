// bench_all: every benchmark figure of the testbed from one run, each the median of N repetitions and, where
// a fair floor exists, its ratio to that floor; printed as a table and written to bench.json
// (docs/performance.md says what each floor means).
//   build-*/tests/bench/bench_all [--quick] [--only SECTION] [--out FILE]
// Everything runs on one core: this process pins itself to CPU 0 and sets LP_NUM_THREADS=1 before the
// first GL context, and the `vsgrasp run` subprocesses get taskset -c 0 and LP_NUM_THREADS=1; except the
// --jobs figure ("jobs2"), which compares one pinned job with one and two unpinned jobs.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/atomic_file.h"
#include "tests/bench/bench_sections.h"
#include "tests/bench/machine_info.h"

namespace {

using namespace vsgrasp::bench;
namespace fs = std::filesystem;

fs::path make_scratch() {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = (fs::path(tmp && *tmp ? tmp : "/tmp") / "bench_all.XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("bench_all: cannot create a folder like " + pattern);
  return pattern;
}

void append(std::vector<Figure>& all, std::vector<Figure> more) {
  for (Figure& f : more) all.push_back(std::move(f));
}

// bench_all's sections, in the order they run (--only names one)
const std::vector<std::string> kSections = {"physics", "render", "look", "compute", "episodes", "jobs"};

// What one bench_all run measured.
struct Results {
  std::vector<Figure> figures;
  nlohmann::ordered_json jobs2;  // the --jobs figure; null unless its section ran
};

// The whole loop from `vsgrasp run`, its floors measured again between its episodes.
std::vector<Figure> loop_figures(const BenchSettings& settings) {
  const auto floors_once = [&] {
    BenchSettings once = settings;
    once.repetitions = 1;
    nlohmann::ordered_json unused;
    std::vector<Figure> floors = physics_figures(once);
    append(floors, render_figures(once, unused));
    return floors;
  };
  return episode_figures(settings, floors_once);
}

// The parts of the loop, the loop itself, then parallel runs of it; only the section `only` names, or all
// when it is empty.
Results measure(const BenchSettings& settings, const std::string& only, nlohmann::ordered_json& machine) {
  const auto wanted = [&](const char* section) { return only.empty() || only == section; };
  Results r;
  if (wanted("physics")) {
    std::cerr << "bench_all: physics...\n";
    append(r.figures, physics_figures(settings));
  }
  if (wanted("render")) {
    std::cerr << "bench_all: render and corner extraction...\n";
    append(r.figures, render_figures(settings, machine));
  }
  if (wanted("look")) {
    std::cerr << "bench_all: lit rendering, sensor model, colour-free corners...\n";
    append(r.figures, look_figures(settings));
  }
  if (wanted("compute")) {
    std::cerr << "bench_all: Kalman, RTRL, critic...\n";
    append(r.figures, compute_figures(settings));
  }
  if (wanted("episodes")) {
    std::cerr << "bench_all: vsgrasp run, " << settings.episodes << " episode(s) per camera size...\n";
    append(r.figures, loop_figures(settings));
  }
  if (wanted("jobs")) {
    std::cerr << "bench_all: vsgrasp run --jobs 1 pinned / unpinned and --jobs 2, " << settings.jobs_episodes
              << " episodes, " << settings.jobs_repetitions << " round(s)...\n";
    r.jobs2 = jobs_figure(settings);
  }
  return r;
}

bool has_figure(const std::vector<Figure>& figures, const std::string& key) {
  return std::any_of(figures.begin(), figures.end(), [&](const Figure& f) { return f.key == key; });
}

std::string text(const nlohmann::ordered_json& machine, const char* key) {
  return machine.at(key).get<std::string>();
}

void print_report(const BenchSettings& settings, const nlohmann::ordered_json& machine, const Results& r) {
  std::printf("bench_all%s: median of N repetitions, wall clock, one core (CPU %d, LP_NUM_THREADS=1)\n",
              settings.quick ? " --quick" : "", settings.cpu);
  std::printf("machine: %s (%d CPUs online), load average %s at start, %s at end\n",
              text(machine, "cpu_model").c_str(), cpu_count(), text(machine, "load_average_start").c_str(),
              text(machine, "load_average_end").c_str());
  if (machine.contains("gl_vendor"))  // from the render section
    std::printf("GL: %s | %s | %s (%s)\n", text(machine, "gl_vendor").c_str(),
                text(machine, "gl_renderer").c_str(), text(machine, "gl_version").c_str(),
                text(machine, "egl_display").c_str());
  std::cout << "\n";
  if (!r.figures.empty()) print_table(std::cout, r.figures);
  for (const char* size : {"320x240", "640x480"}) {
    if (!has_figure(r.figures, std::string("render_") + size)) continue;
    const Figure& render = find_figure(r.figures, std::string("render_") + size);
    std::cout << "render " << size << ": the renderer submits " << render.extra["triangles_renderer"]
              << " triangles, the floor draws " << render.extra["triangles_floor"] << "\n";
  }
  if (!r.jobs2.is_null()) print_jobs_figure(std::cout, r.jobs2);
}

nlohmann::ordered_json bench_json(const std::string& command, const BenchSettings& settings,
                                  const std::string& only, const nlohmann::ordered_json& machine,
                                  const Results& r) {
  nlohmann::ordered_json j;
  j["command"] = command;
  j["quick"] = settings.quick;
  j["sections"] = only.empty() ? nlohmann::ordered_json(kSections) : nlohmann::ordered_json::array({only});
  j["machine"] = machine;
  j["clock"] = "wall (steady_clock); medians of N repetitions; one core (jobs2: one and two cores)";
  j["figures"] = figures_json(r.figures);
  j["jobs2"] = r.jobs2;  // null when its section did not run
  j["jobs2_note"] =
      "throughput of `vsgrasp run --quiet` (paper.yaml ibvs, seed 1): --jobs 1 pinned to one core with "
      "LP_NUM_THREADS=1, --jobs 1 unpinned and --jobs 2 unpinned (LP_NUM_THREADS unset), interleaved, "
      "medians; goal: two jobs >= 1.7x each one-job set-up (docs/performance.md)";
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_all: every benchmark figure against its floor, one table and bench.json"};
  bool quick = false;
  std::string out = "bench.json";
  std::string only;
  app.add_flag("--quick", quick, "few repetitions and one episode per camera size (a smoke test)");
  app.add_option("--only", only, "run one section alone")->check(CLI::IsMember(kSections));
  app.add_option("--out", out, "where bench.json goes (default ./bench.json)");
  CLI11_PARSE(app, argc, argv);
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);

  BenchSettings settings = BenchSettings::make(quick);
  settings.vsgrasp = VSGRASP_CLI;
  try {
    settings.scratch = make_scratch();
    settings.all_cpus = allowed_cpus();  // before pinning: the --jobs figure's unpinned runs use them
    // one core for everything, llvmpipe included
    setenv("LP_NUM_THREADS", "1", 1);
    pin_to_cpu(settings.cpu);
    nlohmann::ordered_json machine;
    machine["cpu_model"] = cpu_model();
    machine["cpus_online"] = cpu_count();
    machine["pinned_cpu"] = settings.cpu;
    machine["LP_NUM_THREADS"] = "1";
    machine["load_average_start"] = load_average();
    const Results results = measure(settings, only, machine);
    machine["load_average_end"] = load_average();

    print_report(settings, machine, results);
    vsgrasp::write_file_atomically(out, bench_json(command, settings, only, machine, results).dump(2) + "\n");
    std::cout << "wrote " << out << "\n";
    fs::remove_all(settings.scratch);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    if (!settings.scratch.empty())
      std::cerr << "bench_all: scratch folder kept: " << settings.scratch << "\n";
    return 1;
  }
  return 0;
}
