// µs per physics step: sim::World (RV-M2 + table + moving tray + cube, motors active) beside a raw Bullet
// world holding the same bodies, constraints and contact settings, built with plain Bullet calls (none
// of vsgrasp's code, raw_bullet_world.h), stepped the same way (stepSimulation(dt, 0, dt)). Goal: ratio
// <= 1.1. bench_all reports the same pair as the median of its repetitions.
//   build-*/tests/bench/bench_physics [steps=2400] [repeats=3]
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "tests/bench/physics_pattern.h"
#include "tests/bench/physics_timing.h"

int main(int argc, char** argv) {
  using namespace vsgrasp::bench;
  const int steps = argc > 1 ? std::atoi(argv[1]) : 2400;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  double best_ours = 1e30, best_raw = 1e30;
  for (int r = 0; r < repeats; ++r) {  // interleaved, best of each (least disturbed by other load)
    best_raw = std::min(best_raw, raw_bullet_us_per_step(steps, TimeSource::kThreadCpu));
    best_ours = std::min(best_ours, world_us_per_step(steps, TimeSource::kThreadCpu));
  }
  std::printf("bench_physics: %d steps x %d repeats (best, thread CPU time), dt = 1/240 s\n", steps, repeats);
  std::printf("  raw Bullet world : %8.2f us/step\n", best_raw);
  std::printf("  sim::World       : %8.2f us/step\n", best_ours);
  std::printf("  ratio World/raw  : %8.3f (goal <= 1.1)\n", best_ours / best_raw);
  std::printf("  real-time factor : %8.1f x (World)\n", (1e6 * kDt) / best_ours);
  return 0;
}
