#include "runs/batch/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace fs = std::filesystem;

FolderLock::FolderLock(FolderLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

FolderLock& FolderLock::operator=(FolderLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

FolderLock FolderLock::lock_existing(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0)
    throw ScenarioError("cannot open " + dir.string() + ": " + std::strerror(errno) +
                        " (choose another output folder)");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw ScenarioError(dir.string() +
                        " is being written by another vsgrasp process right now: wait for it to finish (or "
                        "stop it), or choose another output folder");
  }
  return FolderLock(fd);
}

FolderLock FolderLock::create(const fs::path& dir) {
  std::error_code ec;
  if (dir.has_parent_path()) fs::create_directories(dir.parent_path(), ec);
  if (ec || ::mkdir(dir.c_str(), 0777) != 0) {
    const int err = ec ? ec.value() : errno;
    if (err == EEXIST)
      throw ScenarioError(dir.string() +
                          " appeared while this command started: another vsgrasp process is writing the same "
                          "output folder; wait for it or choose another one");
    throw ScenarioError("cannot create output folder " + dir.string() + ": " + std::strerror(err) +
                        " (choose a writable --out)");
  }
  return lock_existing(dir);
}

}  // namespace vsgrasp::runs
