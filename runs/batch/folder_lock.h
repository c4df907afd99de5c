// One writer per output folder: an exclusive lock that a process holds on the folder it writes.
#pragma once

#include <filesystem>

namespace vsgrasp::runs {

/// An exclusive advisory lock (flock) on a folder, held while the object lives (the fd is close-on-exec);
/// the kernel drops it when the process dies, so a killed run's folder is free again. Movable, not
/// copyable.
class FolderLock {
 public:
  FolderLock() = default;
  FolderLock(FolderLock&& other) noexcept;
  FolderLock& operator=(FolderLock&& other) noexcept;
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock();

  /// Locks the existing folder `dir`; throws ScenarioError ("being written by another vsgrasp process")
  /// when another process holds it.
  static FolderLock lock_existing(const std::filesystem::path& dir);
  /// Creates `dir` (its parents as needed) and locks it; throws ScenarioError when it cannot be created
  /// or when it appeared meanwhile (another process is starting the same folder).
  static FolderLock create(const std::filesystem::path& dir);

  bool held() const { return fd_ >= 0; }

 private:
  explicit FolderLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace vsgrasp::runs
