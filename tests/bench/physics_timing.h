// µs per physics step of sim::World (default scene: RV-M2 + table + moving tray + cube, motors active)
// and of RawWorld (the same bodies in plain Bullet), both commanded with physics_pattern.h.
#pragma once

#include "tests/bench/bench_timer.h"

namespace vsgrasp::bench {

/// A fresh sim::World stepped `steps` times; µs per step on `source`. Prints a warning if it diverged.
double world_us_per_step(int steps, TimeSource source);

/// A fresh RawWorld stepped `steps` times; µs per step on `source`.
double raw_bullet_us_per_step(int steps, TimeSource source);

}  // namespace vsgrasp::bench
