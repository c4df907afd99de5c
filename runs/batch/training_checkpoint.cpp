#include "runs/batch/training_checkpoint.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "common/atomic_file.h"
#include "common/io_failure.h"
#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace fs = std::filesystem;

namespace {

constexpr const char* kCurve = "learning_curve.csv";
constexpr const char* kResults = "results.jsonl";
constexpr const char* kHeldOut = "held_out.csv";

void append_and_sync(const fs::path& path, const std::string& text) {
  errno = 0;
  std::FILE* f = std::fopen(path.c_str(), "ab");
  if (!f) throw_io_failure("cannot open " + path.string() + " for appending");
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  const int error = errno;
  if (std::fclose(f) != 0 || !ok)
    throw std::runtime_error(io_failure("cannot append to " + path.string(), ok ? errno : error));
}

}  // namespace

TrainingCheckpoint::TrainingCheckpoint(fs::path dir, const FolderConfiguration& configuration)
    : dir_(std::move(dir)), identity_(configuration.identity), scenario_(configuration.scenario) {}

TrainingCheckpoint TrainingCheckpoint::start(RunFolder& folder, const FolderConfiguration& configuration,
                                             const std::string& curve_header,
                                             const std::string& held_out_text) {
  folder.create();
  TrainingCheckpoint c(folder.staging_dir(), configuration);
  fs::create_directories(c.dir_ / "checkpoints");
  append_and_sync(c.dir_ / kCurve, curve_header);
  append_and_sync(c.dir_ / kResults, "");
  c.held_out_ = !held_out_text.empty();
  if (c.held_out_) append_and_sync(c.dir_ / kHeldOut, held_out_text);
  c.write_state();
  return c;
}

TrainingCheckpoint TrainingCheckpoint::resume(const RunFolder& folder,
                                              const FolderConfiguration& configuration, int episodes) {
  TrainingCheckpoint c(folder.staging_dir(), configuration);
  const fs::path state_file = c.dir_ / training_kind().record;
  const auto damaged = [&](const std::string& what) {
    return ScenarioError("--resume: " + state_file.string() + ": " + what +
                         " (a damaged checkpoint): start afresh with --overwrite");
  };
  std::uintmax_t curve_bytes = 0, results_bytes = 0, held_out_bytes = 0;
  try {  // a state file edited or damaged by hand: its values are the folder's problem, named
    const auto st = nlohmann::ordered_json::parse(std::ifstream(state_file));
    c.next_episode_ = st.value("next_episode", -1);
    if (c.next_episode_ < 0 || c.next_episode_ > episodes)
      throw ScenarioError("--resume: " + state_file.string() + ": next_episode " +
                          std::to_string(c.next_episode_) + " is outside 0.." + std::to_string(episodes) +
                          " (a damaged checkpoint)");
    c.wall_s_ = st.at("wall_s").get<double>();  // at(): a missing key throws, operator[] would not
    // the two files may hold a partly appended episode beyond the recorded lengths, never less
    for (const auto& [file, key] : {std::pair{kCurve, "curve_bytes"}, std::pair{kResults, "results_bytes"}}) {
      const std::uintmax_t recorded = st.at(key).get<std::uintmax_t>();
      if (!fs::exists(c.dir_ / file) || fs::file_size(c.dir_ / file) < recorded)
        throw ScenarioError("--resume: " + (c.dir_ / file).string() +
                            " is shorter than the checkpoint recorded (" + std::to_string(recorded) +
                            " bytes): the checkpoint is damaged; start afresh with --overwrite");
    }
    curve_bytes = st.at("curve_bytes").get<std::uintmax_t>();
    results_bytes = st.at("results_bytes").get<std::uintmax_t>();
    c.held_out_ = st.contains("held_out_bytes");  // a training with held-out evaluation
    if (c.held_out_) {
      held_out_bytes = st.at("held_out_bytes").get<std::uintmax_t>();
      if (!fs::exists(c.dir_ / kHeldOut) || fs::file_size(c.dir_ / kHeldOut) < held_out_bytes)
        throw ScenarioError("--resume: " + (c.dir_ / kHeldOut).string() +
                            " is shorter than the checkpoint recorded (" + std::to_string(held_out_bytes) +
                            " bytes): the checkpoint is damaged; start afresh with --overwrite");
    }
    c.weights_file_ = st.at("weights_file").get<std::string>();
  } catch (const nlohmann::ordered_json::exception& e) {
    throw damaged(std::string("a value is missing or of the wrong type: ") + e.what());
  }
  // the weights it names lie in its own checkpoints/ folder
  const fs::path weights(c.weights_file_);
  if (!c.weights_file_.empty() && (weights.is_absolute() || *weights.begin() != "checkpoints" ||
                                   std::find(weights.begin(), weights.end(), "..") != weights.end()))
    throw damaged("weights_file '" + c.weights_file_ + "' is not a file under checkpoints/");
  // all checked: cut the files back (a partly appended episode goes)
  fs::resize_file(c.dir_ / kCurve, curve_bytes);
  fs::resize_file(c.dir_ / kResults, results_bytes);
  if (c.held_out_) fs::resize_file(c.dir_ / kHeldOut, held_out_bytes);
  return c;
}

fs::path TrainingCheckpoint::weights_path() const {
  return weights_file_.empty() ? fs::path() : dir_ / weights_file_;
}

fs::path TrainingCheckpoint::curve_path() const { return dir_ / kCurve; }

fs::path TrainingCheckpoint::held_out_path() const { return held_out_ ? dir_ / kHeldOut : fs::path(); }

void TrainingCheckpoint::record_episode(int episode, const std::string& curve_rows,
                                        const std::string& result_line,
                                        const std::function<void(const fs::path&)>& save_weights,
                                        double wall_s) {
  append_and_sync(dir_ / kCurve, curve_rows);
  append_and_sync(dir_ / kResults, result_line);
  char name[64];
  std::snprintf(name, sizeof name, "checkpoints/after_episode_%04d.weights", episode);
  save_weights(dir_ / name);
  const std::string previous = weights_file_;
  next_episode_ = episode + 1;
  weights_file_ = name;
  wall_s_ = wall_s;
  write_state();
  if (!previous.empty() && previous != weights_file_) fs::remove(dir_ / previous);
}

void TrainingCheckpoint::record_held_out(const std::string& rows, double wall_s) {
  if (!held_out_)
    throw std::logic_error("TrainingCheckpoint: held-out rows for a training without held_out.csv");
  append_and_sync(dir_ / kHeldOut, rows);
  wall_s_ = wall_s;
  write_state();
}

void TrainingCheckpoint::finish() {
  fs::remove(dir_ / training_kind().record);
  fs::remove_all(dir_ / "checkpoints");
}

void TrainingCheckpoint::write_state() {
  nlohmann::ordered_json st;
  st["identity"] = identity_;
  st["scenario_resolved"] = scenario_;  // names the keys of a different scenario_resolved_hash
  st["next_episode"] = next_episode_;
  st["curve_bytes"] = fs::file_size(dir_ / kCurve);
  st["results_bytes"] = fs::file_size(dir_ / kResults);
  if (held_out_) st["held_out_bytes"] = fs::file_size(dir_ / kHeldOut);
  st["weights_file"] = weights_file_;
  st["wall_s"] = wall_s_;
  write_file_atomically(dir_ / training_kind().record, st.dump(2) + "\n");
}

}  // namespace vsgrasp::runs
