#include "runs/batch/run_folder.h"

#include <filesystem>
#include <fstream>
#include <set>

#include "runs/batch/results_log.h"
#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

/// Throws ScenarioError unless the folder's manifest describes this run.
void check_same_run(const fs::path& dir, const Json& manifest, const Json& identity, const Shard& shard,
                    const Json& scenario) {
  auto diffs = identity_differences(manifest["identity"], dir.string(), identity, "this command");
  if (manifest.contains("scenario")) {  // the keys behind a different scenario_hash
    const auto keys = scenario_differences(manifest["scenario"], dir.string(), scenario, "this command");
    diffs.insert(diffs.end(), keys.begin(), keys.end());
  }
  const Shard theirs{manifest["shard"].value("index", 0), manifest["shard"].value("count", 1)};
  if (!(theirs == shard))
    diffs.push_back("shard: " + to_string(theirs) + " in " + dir.string() + ", " + to_string(shard) +
                    " in this command");
  if (diffs.empty()) return;
  std::string text;
  for (const auto& d : diffs) text += "\n  " + d;
  throw ScenarioError("--resume " + dir.string() + ": the folder holds another run configuration:" + text +
                      "\nre-run its original command (manifest.json: command_line) with --resume, or give "
                      "another --out");
}

fs::path staging_of(const std::string& dir) { return fs::path(dir + ".partial"); }

}  // namespace

void RunFolder::write_manifest(const ManifestInputs& inputs) {
  const fs::path path = output.staging_dir() / "manifest.json";
  if (previous_manifest.is_null()) {
    output.begin();
    write_file_atomically(path, make_manifest(inputs).dump(2) + "\n");
    return;
  }
  if (previous_manifest.contains("gl") && previous_manifest["gl"] != inputs.gl) {
    throw ScenarioError("--resume " + output.final_dir().string() + ": this machine renders with " +
                        inputs.gl.value("gl_renderer", std::string("?")) + ", the run was started with " +
                        previous_manifest["gl"].value("gl_renderer", std::string("?")) +
                        "; images and trajectories could differ: resume on a machine like the first");
  }
  Json m = previous_manifest;
  const Json fresh = make_manifest(inputs);
  Json start = {{"start_time", fresh["start_time"]},
                {"command_line", fresh["command_line"]},
                {"host", fresh["host"]},
                {"jobs", fresh["jobs"]},
                {"episodes_already_done", lines.size()}};
  m["resumes"].push_back(start);
  write_file_atomically(path, m.dump(2) + "\n");
}

namespace {

/// Every refusal of open_run_folder, with DIR.partial (if any) locked by the caller; changes nothing.
void check_folder_state(const std::string& dir, bool overwrite, bool resume, const Json& identity,
                        const Shard& shard, const Json& scenario) {
  const fs::path staging = staging_of(dir);
  const bool staged_run = fs::exists(staging / "manifest.json");
  if (resume && !overwrite && fs::is_directory(dir)) {  // a finished run: it must be this one
    check_same_run(dir, read_manifest(dir), identity, shard, scenario);
    return;
  }
  if (!resume && !overwrite && fs::exists(staging)) {
    std::size_t finished = 0;
    if (fs::exists(staging / "results.jsonl")) {
      std::ifstream in(staging / "results.jsonl");
      for (std::string l; std::getline(in, l);) ++finished;
    }
    if (!staged_run)
      throw ScenarioError("--out " + dir + ": " + staging.string() +
                          " exists and is not an interrupted vsgrasp run (no manifest.json): move it away or "
                          "choose another --out");
    throw ScenarioError("--out " + dir + ": " + staging.string() + " holds an interrupted run (" +
                        std::to_string(finished) + " episodes finished): continue it with --resume " + dir +
                        ", or pass --overwrite to discard it");
  }
  if (resume && !overwrite && fs::is_directory(staging) && !staged_run && !fs::is_empty(staging)) {
    const bool training = fs::exists(staging / "train_state.json");
    throw ScenarioError(
        "--resume " + dir + ": " + staging.string() + " is not an interrupted `vsgrasp run` (" +
        (training ? "it holds a training checkpoint: continue it with `vsgrasp train ... --resume`"
                  : "no manifest.json: move it away or choose another folder") +
        "); nothing was changed");
  }
  const RunOutput final_folder(dir, overwrite);  // existing without --overwrite, or not ours to replace
  if (overwrite) check_ours_to_replace(staging, "--overwrite would replace it");
  if (resume && !overwrite && fs::is_directory(staging) && staged_run)
    check_same_run(staging, read_manifest(staging), identity, shard, scenario);
}

FolderLock lock_staging_if_any(const std::string& dir) {
  const fs::path staging = staging_of(dir);
  return fs::is_directory(staging) ? FolderLock::lock_existing(staging) : FolderLock();
}

}  // namespace

void check_run_folder(const std::string& dir, bool overwrite, bool resume, const Json& identity,
                      const Shard& shard, const Json& scenario) {
  const FolderLock lock = lock_staging_if_any(dir);
  check_folder_state(dir, overwrite, resume, identity, shard, scenario);
}

RunFolder open_run_folder(const std::string& dir, bool overwrite, bool resume, const Json& identity,
                          const Shard& shard, const Json& scenario, const std::vector<int>& episode_order) {
  const fs::path staging = staging_of(dir);
  // nothing in DIR.partial is looked at, kept or removed while another process writes it
  FolderLock lock = lock_staging_if_any(dir);
  check_folder_state(dir, overwrite, resume, identity, shard, scenario);
  if (resume && !overwrite && fs::is_directory(dir)) {
    RunFolder done{RunOutput(dir, true), {}, true, Json()};
    return done;
  }
  RunFolder f{RunOutput(dir, overwrite), {}, false, Json()};
  f.output.adopt_lock(std::move(lock));
  if (resume && !overwrite && fs::exists(staging / "manifest.json")) {
    f.previous_manifest = read_manifest(staging);
    f.lines = recover_results(staging / "results.jsonl", episode_order);
    std::set<int> kept(episode_order.begin(), episode_order.begin() + static_cast<long>(f.lines.size()));
    for (const auto& e : fs::directory_iterator(staging)) {
      const std::string name = e.path().filename().string();
      const bool episode = name.rfind("episode_", 0) == 0 && e.is_directory();
      if ((episode && !kept.count(std::stoi(name.substr(8)))) || e.path().extension() == ".tmp")
        fs::remove_all(e.path());
    }
    f.output.continue_staging();
  }
  return f;  // a new run (also --resume of a run killed before its manifest was written): write_manifest
             // creates the folder, once the workers have started
}

}  // namespace vsgrasp::runs
