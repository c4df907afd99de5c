#include "runs/batch/run_folder.h"

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "common/atomic_file.h"
#include "runs/batch/output_paths.h"
#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const FolderKind& run_kind() {
  static const FolderKind kind{"run", "vsgrasp run", true, "manifest.json", "scenario"};
  return kind;
}

const FolderKind& training_kind() {
  static const FolderKind kind{"training", "vsgrasp train", false, "train_state.json", "scenario_resolved"};
  return kind;
}

namespace {

fs::path staging_of(const std::string& dir) { return fs::path(dir + ".partial"); }

/// The kind whose record DIR.partial holds, the more specific record first (a training's folder holds a
/// manifest.json as well); null for none.
const FolderKind* kind_held_in(const fs::path& staging) {
  for (const FolderKind* kind : {&training_kind(), &run_kind()})
    if (fs::exists(staging / kind->record)) return kind;
  return nullptr;
}

/// What DIR.partial holds instead of an interrupted folder of `kind`: another kind's checkpoint, or nothing.
std::string what_it_holds(const FolderKind* held, const FolderKind& kind) {
  if (held == nullptr) return "no " + kind.record;
  return "it holds a " + held->noun + " checkpoint: continue it with `" + held->command + " ... --resume`";
}

/// A record (DIR.partial's) or a manifest (DIR's): a JSON object with an identity.
Json read_record(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw ScenarioError(file.string() + ": cannot be read; this is not a vsgrasp output folder");
  Json j = Json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("identity"))
    throw ScenarioError(
        file.string() +
        ": not valid JSON or no identity (a damaged folder): start afresh with --overwrite, or "
        "choose another --out");
  return j;
}

/// Throws ScenarioError unless `saved` (the record or manifest of the folder `where`) has this command's
/// configuration, listing every difference.
void check_same_configuration(const std::string& where, const Json& saved, const std::string& scenario_key,
                              const FolderKind& kind, const FolderConfiguration& c) {
  std::vector<std::string> diffs;
  Shard theirs;
  try {  // a record edited or damaged by hand: its JSON types are the folder's problem, named
    diffs = identity_differences(saved["identity"], where, c.identity, "this command");
    if (saved.contains(scenario_key)) {  // the keys behind a different scenario hash
      const auto keys = scenario_differences(saved[scenario_key], where, c.scenario, "this command");
      diffs.insert(diffs.end(), keys.begin(), keys.end());
    }
    if (saved.contains("shard")) {
      const Json& shard = saved["shard"];
      if (!shard.is_object() || !shard.value("index", Json()).is_number_integer() ||
          !shard.value("count", Json()).is_number_integer())
        throw ScenarioError(where +
                            ": its \"shard\" is not {\"index\": i, \"count\": n} (a damaged folder): "
                            "start afresh with --overwrite, or choose another --out");
      theirs = Shard{shard["index"].get<int>(), shard["count"].get<int>()};
    }
  } catch (const Json::exception& e) {
    throw ScenarioError(where + ": a value of its record has the wrong type (a damaged folder: " + e.what() +
                        "): start afresh with --overwrite, or choose another --out");
  }
  if (!(theirs == c.shard))
    diffs.push_back("shard: " + to_string(theirs) + " in " + where + ", " + to_string(c.shard) +
                    " in this command");
  if (diffs.empty()) return;
  std::string text;
  for (const auto& d : diffs) text += "\n  " + d;
  throw ScenarioError("--resume " + where + ": the folder holds another " + kind.noun +
                      " configuration (other settings):" + text +
                      "\nre-run its original command (manifest.json: command_line) with --resume, or give "
                      "another --out");
}

std::size_t lines_in(const fs::path& file) {
  std::size_t n = 0;
  std::ifstream in(file);
  for (std::string l; std::getline(in, l);) ++n;
  return n;
}

/// DIR, about to be written: absent, or with `overwrite` a vsgrasp output folder.
void check_replaceable(const fs::path& dir, bool overwrite) {
  if (dir.empty()) throw ScenarioError("--out: an output folder is required");
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw ScenarioError("--out " + dir.string() + ": exists and is not a folder (choose another name)");
  if (fs::exists(dir) && !overwrite)
    throw ScenarioError("--out " + dir.string() +
                        ": folder exists; choose another folder or pass --overwrite to replace it");
  if (overwrite) check_ours_to_replace(dir, "--overwrite would replace it");
}

/// A DIR.partial in the way of a command without --resume or --overwrite.
[[noreturn]] void refuse_staging_in_the_way(const std::string& dir, const FolderKind* held,
                                            const FolderKind& kind) {
  const fs::path staging = staging_of(dir);
  if (held != &kind)
    throw ScenarioError("--out " + dir + ": " + staging.string() +
                        " exists and is not an interrupted vsgrasp " + kind.noun + " (" +
                        what_it_holds(held, kind) + "): move it away or choose another --out");
  throw ScenarioError("--out " + dir + ": " + staging.string() + " holds an interrupted " + kind.noun + " (" +
                      std::to_string(lines_in(staging / "results.jsonl")) +
                      " episodes finished): continue it with " +
                      (kind.resume_names_the_folder ? "--resume " + dir : std::string("--resume")) +
                      ", or pass --overwrite to discard it");
}

/// Every refusal of open_run_folder, with DIR.partial (if any) locked by the caller; changes nothing.
void check_folder_state(const FolderRequest& r, const FolderKind& kind, const FolderConfiguration& c) {
  const fs::path staging = staging_of(r.dir);
  const FolderKind* held = kind_held_in(staging);
  const bool resumable = held == &kind;
  const bool continuing = r.resume && !r.overwrite;
  if (continuing && fs::is_directory(r.dir)) {  // a finished folder: it must be this one, and alone
    if (resumable)
      throw ScenarioError("--resume: both " + r.dir + " and " + staging.string() + " exist; finishing the " +
                          kind.noun + " would replace " + r.dir + ": move one of them away");
    check_same_configuration(r.dir, read_record(fs::path(r.dir) / "manifest.json"), "scenario", kind, c);
    return;
  }
  if (!r.resume && !r.overwrite && fs::exists(staging)) refuse_staging_in_the_way(r.dir, held, kind);
  if (continuing && fs::is_directory(staging) && !resumable && !fs::is_empty(staging))
    throw ScenarioError("--resume " + r.dir + ": " + staging.string() + " is not an interrupted `" +
                        kind.command + "` (" + what_it_holds(held, kind) +
                        (held ? "" : ": move it away or choose another folder") + "); nothing was changed");
  check_replaceable(r.dir, r.overwrite);
  if (r.overwrite) check_ours_to_replace(staging, "--overwrite would replace it");
  if (continuing && resumable)
    check_same_configuration(staging.string(), read_record(staging / kind.record), kind.scenario_key, kind,
                             c);
}

FolderLock lock_staging_if_any(const std::string& dir) {
  const fs::path staging = staging_of(dir);
  return fs::is_directory(staging) ? FolderLock::lock_existing(staging) : FolderLock();
}

}  // namespace

RunFolder::RunFolder(fs::path final_dir, bool overwrite)
    : final_(std::move(final_dir)), staging_(final_.string() + ".partial"), overwrite_(overwrite) {}

RunFolder RunFolder::fresh(const std::string& dir, bool overwrite) {
  check_replaceable(dir, overwrite);
  return RunFolder(dir, overwrite);
}

fs::path RunFolder::episode_dir(int episode) const {
  std::ostringstream name;
  name << "episode_" << std::setw(4) << std::setfill('0') << episode;
  fs::path dir = staging_ / name.str();
  fs::create_directories(dir);
  return dir;
}

void RunFolder::create() {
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
  created_ = true;
}

void RunFolder::write_manifest(const ManifestInputs& inputs, std::size_t episodes_done) {
  const fs::path path = staging_ / "manifest.json";
  if (state_ == State::kNew && !created_) create();
  if (previous_manifest_.is_null()) {
    write_file_atomically(path, make_manifest(inputs).dump(2) + "\n");
    return;
  }
  const auto renderer = [](const Json& gl) {
    return gl.is_object() ? gl.value("gl_renderer", std::string("?")) : std::string("?");
  };
  if (previous_manifest_.contains("gl") && previous_manifest_["gl"] != inputs.gl) {
    throw ScenarioError("--resume " + final_.string() + ": this machine renders with " + renderer(inputs.gl) +
                        ", the run was started with " + renderer(previous_manifest_["gl"]) +
                        "; images and trajectories could differ: resume on a machine like the first");
  }
  Json m = previous_manifest_;
  if (m.contains("resumes") && !m["resumes"].is_array())
    throw ScenarioError("--resume " + final_.string() +
                        ": its manifest.json's \"resumes\" is not a list (a "
                        "damaged folder): start afresh with --overwrite");
  const Json fresh = make_manifest(inputs);
  Json start = {{"start_time", fresh["start_time"]},
                {"command_line", fresh["command_line"]},
                {"host", fresh["host"]},
                {"jobs", fresh["jobs"]},
                {"episodes_already_done", episodes_done}};
  m["resumes"].push_back(start);
  write_file_atomically(path, m.dump(2) + "\n");
}

void RunFolder::commit() {
  if (fs::exists(final_) && !overwrite_)  // it did not exist at the start: another process wrote it since
    throw std::runtime_error(final_.string() +
                             " appeared while this run was in progress (another process?); "
                             "it is left as it is and this run's output stays in " +
                             staging_.string());
  if (fs::exists(final_)) fs::remove_all(final_);
  fs::rename(staging_, final_);
}

void check_run_folder(const FolderRequest& request, const FolderKind& kind,
                      const FolderConfiguration& configuration) {
  const FolderLock lock = lock_staging_if_any(request.dir);
  check_folder_state(request, kind, configuration);
}

RunFolder open_run_folder(const FolderRequest& request, const FolderKind& kind,
                          const FolderConfiguration& configuration) {
  FolderLock lock = lock_staging_if_any(request.dir);
  check_folder_state(request, kind, configuration);
  RunFolder f(request.dir, request.overwrite);
  const bool continuing = request.resume && !request.overwrite;
  if (continuing && fs::is_directory(f.final_)) {
    f.state_ = RunFolder::State::kComplete;
    return f;
  }
  f.lock_ = std::move(lock);
  if (continuing && fs::exists(f.staging_ / kind.record)) {
    f.state_ = RunFolder::State::kResumed;
    if (fs::exists(f.staging_ / "manifest.json"))
      f.previous_manifest_ = read_record(f.staging_ / "manifest.json");
  } else {
    f.nothing_to_resume_ = continuing;  // also a folder killed before its record: create() replaces it
  }
  return f;
}

}  // namespace vsgrasp::runs
