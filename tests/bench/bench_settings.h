// How much bench_all measures: repetitions per figure and the size of one repetition, full or --quick.
#pragma once

#include <filesystem>
#include <string>

namespace vsgrasp::bench {

struct BenchSettings {
  bool quick = false;
  int repetitions = 9;       // N of every in-process figure (median of N)
  int physics_steps = 960;   // physics steps per repetition (4 s of simulated time)
  int frames = 40;           // rendered frames per repetition
  int calls = 2000;          // calls per repetition of the µs-scale figures (Kalman; /10 for RTRL, critic)
  int episodes = 9;          // paper.yaml ibvs episodes per camera size (N of the episode figures)
  int jobs_episodes = 10;    // episodes of one `vsgrasp run` of the --jobs figure
  int jobs_repetitions = 5;  // A B C rounds of the --jobs figure (median of each set-up)
  int cpu = 0;               // the one core everything runs on
  std::string all_cpus;      // the CPUs this process may use before it pins itself (taskset list)
  std::string vsgrasp;       // the vsgrasp binary
  std::filesystem::path scratch;  // a fresh temporary folder for scenario copies and runs

  /// The full settings, or --quick's: N = 3, small repetitions, one episode per size, and --jobs runs of
  /// two episodes, one round.
  static BenchSettings make(bool quick) {
    BenchSettings s;
    s.quick = quick;
    if (quick) {
      s.repetitions = 3;
      s.physics_steps = 240;
      s.frames = 10;
      s.calls = 200;
      s.episodes = 1;
      s.jobs_episodes = 2;
      s.jobs_repetitions = 1;
    }
    return s;
  }
};

}  // namespace vsgrasp::bench
