#include "runs/batch/run_output.h"

#include <cstdio>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace fs = std::filesystem;

RunOutput::RunOutput(fs::path final_dir, bool overwrite)
    : final_(std::move(final_dir)), overwrite_(overwrite) {
  if (final_.empty()) throw ScenarioError("--out: an output folder is required");
  staging_ = final_;
  staging_ += ".partial";
  if (fs::exists(final_) && !fs::is_directory(final_)) {
    throw ScenarioError("--out " + final_.string() + ": exists and is not a folder (choose another name)");
  }
  if (fs::exists(final_) && !overwrite_) {
    throw ScenarioError("--out " + final_.string() +
                        ": folder exists; choose another folder or pass --overwrite to replace it");
  }
  if (overwrite_) check_ours_to_replace(final_, "--overwrite would replace it");
}

void RunOutput::begin() {
  if (fs::exists(staging_)) {  // a stale staging folder: ours to replace, and nobody writing it
    if (!lock_.held()) lock_ = FolderLock::lock_existing(staging_);
    check_ours_to_replace(staging_, "starting the run would replace it");
    std::error_code ec;
    fs::remove_all(staging_, ec);
    if (ec)
      throw ScenarioError("cannot remove the stale " + staging_.string() + ": " + ec.message() +
                          " (remove it by hand)");
  }
  lock_ = FolderLock::create(staging_);
}

void RunOutput::continue_staging() {
  if (!lock_.held()) lock_ = FolderLock::lock_existing(staging_);
}

fs::path RunOutput::episode_dir(int episode) const {
  std::ostringstream name;
  name << "episode_" << std::setw(4) << std::setfill('0') << episode;
  fs::path dir = staging_ / name.str();
  fs::create_directories(dir);
  return dir;
}

void RunOutput::commit() {
  if (fs::exists(final_) && !overwrite_)  // it did not exist at the start: another process wrote it since
    throw std::runtime_error(final_.string() +
                             " appeared while this run was in progress (another process?); "
                             "it is left as it is and this run's output stays in " +
                             staging_.string());
  if (fs::exists(final_)) fs::remove_all(final_);
  fs::rename(staging_, final_);
}

}  // namespace vsgrasp::runs
