// The output folder of a run, written so that nothing half-written is left under the final name:
// everything goes to DIR.partial/ and is renamed to DIR/ when the run completes.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "common/atomic_file.h"
#include "runs/batch/folder_lock.h"
#include "runs/batch/output_paths.h"

namespace vsgrasp::runs {

class RunOutput {
 public:
  /// Checks that `final_dir` (as output_folder_path() made it) can be written: if it exists and
  /// `overwrite` is false, throws ScenarioError naming it and the --overwrite flag; with `overwrite`, it
  /// must be a vsgrasp output folder (check_ours_to_replace). Creates nothing yet.
  RunOutput(std::filesystem::path final_dir, bool overwrite);

  /// Creates and locks the staging folder DIR.partial (a stale one from an interrupted run is removed,
  /// once locked). Throws ScenarioError naming the folder when it cannot be created (not writable, a file
  /// on the path, ...) or when another process is writing it.
  void begin();
  /// Keeps (and locks) the staging folder of an interrupted run (`vsgrasp run --resume`).
  void continue_staging();
  /// Takes over the lock on DIR.partial that the caller took before looking into it.
  void adopt_lock(FolderLock lock) { lock_ = std::move(lock); }
  /// The folder to write into while the run is in progress.
  const std::filesystem::path& staging_dir() const { return staging_; }
  /// A per-episode sub-folder, e.g. episode_0003/, created on demand.
  std::filesystem::path episode_dir(int episode) const;
  /// Replaces DIR by the staging folder (atomic rename on one file system).
  void commit();

  const std::filesystem::path& final_dir() const { return final_; }

 private:
  std::filesystem::path final_;
  std::filesystem::path staging_;
  bool overwrite_;
  FolderLock lock_;  // on the staging folder while this process writes it
};

/// Writes through a temporary file and a rename (common/atomic_file.h).
using vsgrasp::write_file_atomically;

}  // namespace vsgrasp::runs
