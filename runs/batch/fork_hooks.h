// The worker pool's hooks for a host process that embeds the library (runs/batch/episode_pool.h).
#pragma once

#include <functional>

namespace vsgrasp::runs {

/// What a host process must do around each worker's fork, e.g. an embedding interpreter's own fork
/// protocol (the Python module sets CPython's); `on_signal` runs when a wait for the workers is interrupted
/// by a signal and may throw to stop the run. All empty by default.
struct ForkHooks {
  std::function<void()> before, in_parent, in_child, on_signal;
};
void set_fork_hooks(ForkHooks hooks);

}  // namespace vsgrasp::runs
