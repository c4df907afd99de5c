// posix_spawn attributes for a child program the tool starts (the video encoder, the report script): the
// child begins with an empty signal mask and SIGPIPE at its default action, whatever the parent blocks or
// ignores.
#pragma once
#include <spawn.h>

namespace vsgrasp {

/// RAII posix_spawnattr_t with the mask cleared and SIGPIPE's default restored; get() for posix_spawn.
class ChildSpawnAttributes {
 public:
  ChildSpawnAttributes();
  ~ChildSpawnAttributes();
  ChildSpawnAttributes(const ChildSpawnAttributes&) = delete;
  ChildSpawnAttributes& operator=(const ChildSpawnAttributes&) = delete;
  const posix_spawnattr_t* get() const { return &attr_; }

 private:
  posix_spawnattr_t attr_;
};

}  // namespace vsgrasp
