// bench_all's physics figure: our World against the same bodies in raw Bullet, interleaved repetitions.
#include "tests/bench/bench_sections.h"
#include "tests/bench/bench_timer.h"
#include "tests/bench/physics_timing.h"

namespace vsgrasp::bench {

std::vector<Figure> physics_figures(const BenchSettings& settings) {
  std::vector<double> ours, raw;
  for (int r = 0; r < settings.repetitions; ++r) {  // interleaved: a load swing hits both alike
    raw.push_back(raw_bullet_us_per_step(settings.physics_steps, TimeSource::kWall));
    ours.push_back(world_us_per_step(settings.physics_steps, TimeSource::kWall));
  }
  const FigureLabel label{
      .key = "physics_step",
      .name = "physics step (1/240 s)",
      .unit = "us",
      .repetition =
          std::to_string(settings.physics_steps) + " steps of a fresh world (construction not timed)",
      .floor_note =
          "floor: a raw Bullet world with the same bodies, constraints and contact settings "
          "(raw_bullet_world.h), the same command pattern, stepSimulation(dt, 0, dt)"};
  return {make_figure(label, ours, raw)};
}

}  // namespace vsgrasp::bench
