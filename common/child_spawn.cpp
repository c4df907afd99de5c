#include "common/child_spawn.h"

#include <csignal>

namespace vsgrasp {

ChildSpawnAttributes::ChildSpawnAttributes() {
  posix_spawnattr_init(&attr_);
  sigset_t signals;
  sigemptyset(&signals);
  posix_spawnattr_setsigmask(&attr_, &signals);
  sigaddset(&signals, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr_, &signals);
  posix_spawnattr_setflags(&attr_, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
}

ChildSpawnAttributes::~ChildSpawnAttributes() { posix_spawnattr_destroy(&attr_); }

}  // namespace vsgrasp
