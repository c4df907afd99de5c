#include "runs/run_output.h"

#include <cstdio>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "runs/scenario_error.h"

namespace vsgrasp::runs {
namespace fs = std::filesystem;

RunOutput::RunOutput(fs::path final_dir, bool overwrite)
    : final_(std::move(final_dir)), overwrite_(overwrite) {
  if (final_.empty()) throw ScenarioError("--out: an output folder is required");
  staging_ = final_;
  staging_ += ".partial";
  if (fs::exists(final_) && !overwrite_) {
    throw ScenarioError("--out " + final_.string() +
                        ": folder exists; choose another folder or pass --overwrite to replace it");
  }
  if (fs::exists(final_) && !fs::is_directory(final_)) {
    throw ScenarioError("--out " + final_.string() + ": exists and is not a folder");
  }
}

void RunOutput::begin() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
  fs::create_directories(staging_, ec);
  if (ec) {
    throw ScenarioError("cannot create output folder " + staging_.string() + ": " + ec.message() +
                        " (choose a writable --out)");
  }
}

fs::path RunOutput::episode_dir(int episode) const {
  std::ostringstream name;
  name << "episode_" << std::setw(4) << std::setfill('0') << episode;
  fs::path dir = staging_ / name.str();
  fs::create_directories(dir);
  return dir;
}

void RunOutput::commit() {
  if (fs::exists(final_)) fs::remove_all(final_);
  fs::rename(staging_, final_);
}

}  // namespace vsgrasp::runs
