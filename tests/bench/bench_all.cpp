// bench_all: every benchmark figure of the testbed from one run, each the median of N repetitions and, where
// a fair floor exists, its ratio to that floor; printed as a table and written to bench.json
// (docs/performance.md says what each floor means).
//   build-*/tests/bench/bench_all [--quick] [--out FILE]
// Everything runs on one core: this process pins itself to CPU 0 and sets LP_NUM_THREADS=1 before the
// first GL context, and the `vsgrasp run` subprocesses get taskset -c 0 and LP_NUM_THREADS=1.
#include <CLI/CLI.hpp>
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

// The parts of the loop, then the loop itself, whose floors are measured again between its episodes.
std::vector<Figure> measure(const BenchSettings& settings, nlohmann::ordered_json& machine) {
  std::vector<Figure> figures;
  std::cerr << "bench_all: physics...\n";
  append(figures, physics_figures(settings));
  std::cerr << "bench_all: render and corner extraction...\n";
  append(figures, render_figures(settings, machine));
  std::cerr << "bench_all: Kalman, RTRL, critic...\n";
  append(figures, compute_figures(settings));
  std::cerr << "bench_all: vsgrasp run, " << settings.episodes << " episode(s) per camera size...\n";
  const auto floors_once = [&] {
    BenchSettings once = settings;
    once.repetitions = 1;
    nlohmann::ordered_json unused;
    std::vector<Figure> floors = physics_figures(once);
    append(floors, render_figures(once, unused));
    return floors;
  };
  append(figures, episode_figures(settings, floors_once));
  return figures;
}

std::string text(const nlohmann::ordered_json& machine, const char* key) {
  return machine.at(key).get<std::string>();
}

void print_report(const BenchSettings& settings, const nlohmann::ordered_json& machine,
                  const std::vector<Figure>& figures) {
  std::printf("bench_all%s: median of N repetitions, wall clock, one core (CPU %d, LP_NUM_THREADS=1)\n",
              settings.quick ? " --quick" : "", settings.cpu);
  std::printf("machine: %s (%d CPUs online), load average %s at start, %s at end\n",
              text(machine, "cpu_model").c_str(), cpu_count(), text(machine, "load_average_start").c_str(),
              text(machine, "load_average_end").c_str());
  std::printf("GL: %s | %s | %s (%s)\n\n", text(machine, "gl_vendor").c_str(),
              text(machine, "gl_renderer").c_str(), text(machine, "gl_version").c_str(),
              text(machine, "egl_display").c_str());
  print_table(std::cout, figures);
  for (const char* size : {"320x240", "640x480"}) {
    const Figure& render = find_figure(figures, std::string("render_") + size);
    std::cout << "render " << size << ": the renderer submits " << render.extra["triangles_renderer"]
              << " triangles, the floor draws " << render.extra["triangles_floor"] << "\n";
  }
  std::cout << "real-time factor with --jobs 2: not measured yet (bench.json \"jobs2\": null)\n";
}

nlohmann::ordered_json bench_json(const std::string& command, const BenchSettings& settings,
                                  const nlohmann::ordered_json& machine, const std::vector<Figure>& figures) {
  nlohmann::ordered_json j;
  j["command"] = command;
  j["quick"] = settings.quick;
  j["machine"] = machine;
  j["clock"] = "wall (steady_clock); medians of N repetitions; one core";
  j["figures"] = figures_json(figures);
  j["jobs2"] = nullptr;  // placeholder, see jobs2_note
  j["jobs2_note"] =
      "placeholder: the real-time factor of a paper.yaml ibvs run with `vsgrasp run --jobs 2` goes here "
      "once that option exists (to be added by its author)";
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"bench_all: every benchmark figure against its floor, one table and bench.json"};
  bool quick = false;
  std::string out = "bench.json";
  app.add_flag("--quick", quick, "few repetitions and one episode per camera size (a smoke test)");
  app.add_option("--out", out, "where bench.json goes (default ./bench.json)");
  CLI11_PARSE(app, argc, argv);
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);

  BenchSettings settings = BenchSettings::make(quick);
  settings.vsgrasp = VSGRASP_CLI;
  try {
    settings.scratch = make_scratch();
    // one core for everything, llvmpipe included
    setenv("LP_NUM_THREADS", "1", 1);
    pin_to_cpu(settings.cpu);
    nlohmann::ordered_json machine;
    machine["cpu_model"] = cpu_model();
    machine["cpus_online"] = cpu_count();
    machine["pinned_cpu"] = settings.cpu;
    machine["LP_NUM_THREADS"] = "1";
    machine["load_average_start"] = load_average();
    const std::vector<Figure> figures = measure(settings, machine);
    machine["load_average_end"] = load_average();

    print_report(settings, machine, figures);
    vsgrasp::write_file_atomically(out, bench_json(command, settings, machine, figures).dump(2) + "\n");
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
