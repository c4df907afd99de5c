#include "tests/bench/physics_timing.h"

#include <cstdio>

#include "sim/world.h"
#include "tests/bench/physics_pattern.h"
#include "tests/bench/raw_bullet_world.h"

namespace vsgrasp::bench {

double world_us_per_step(int steps, TimeSource source) {
  sim::World world;  // defaults: the same scene as RawWorld
  Eigen::VectorXd q(5);
  const double t0 = now_us(source);
  for (int s = 0; s < steps; ++s) {
    const double tn = world.time_s() + world.dt_s();
    for (int i = 0; i < 5; ++i) q[i] = target(i, tn);
    world.set_position_targets(q);
    world.set_gripper_target(finger_target(tn) * 2);
    world.step();
  }
  const double t1 = now_us(source);
  if (world.diverged()) std::printf("warning: sim::World diverged\n");
  return (t1 - t0) / steps;
}

double raw_bullet_us_per_step(int steps, TimeSource source) {
  RawWorld raw;
  const double t0 = now_us(source);
  for (int s = 0; s < steps; ++s) raw.step();
  const double t1 = now_us(source);
  return (t1 - t0) / steps;
}

}  // namespace vsgrasp::bench
