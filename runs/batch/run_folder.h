// The run folder: the one output folder protocol of `run`, `sweep`'s points, `train` and `merge`. A command
// writes DIR.partial/ under an exclusive lock and renames it to DIR/ when it is done, so nothing
// half-written is left under the final name. Before anything is written, the folder's state decides
// between a new folder, the continuation of an interrupted one and nothing to do, and a folder never
// mixes two configurations: what it holds must have this command's identity before anything in it is kept.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "runs/batch/folder_lock.h"
#include "runs/batch/run_manifest.h"
#include "runs/batch/shard.h"

namespace vsgrasp::runs {

/// What sets one kind of run folder apart, as far as the protocol needs it: how messages name it, and
/// the record that makes an interrupted DIR.partial resumable. The record holds the configuration the
/// folder continues: "identity", the resolved scenario under `scenario_key` and, for a run, "shard".
struct FolderKind {
  std::string noun;              // "run", "training"
  std::string command;           // the command that continues one: "vsgrasp run"
  bool resume_names_the_folder;  // `--resume DIR` (run) or the flag `--resume` (train)
  std::string record;            // in DIR.partial: "manifest.json", "train_state.json"
  std::string scenario_key;      // the record's resolved scenario: "scenario", "scenario_resolved"
};

/// A batch of episodes (`vsgrasp run`, a sweep's point, a shard): resumed from its manifest.json.
const FolderKind& run_kind();
/// A FIRL training (`vsgrasp train`): resumed from its checkpoint, train_state.json (docs/firl.md).
const FolderKind& training_kind();

/// What a command asks of its folder: `dir` as output_folder_path() made it, and its flags.
struct FolderRequest {
  std::string dir;
  bool overwrite = false;  // replace DIR and DIR.partial (vsgrasp folders only); wins over `resume`
  bool resume = false;     // continue DIR.partial, or leave a complete DIR alone; nothing there: start
};

/// What the folder's contents must be to be kept: this command's configuration.
struct FolderConfiguration {
  nlohmann::ordered_json identity;
  Shard shard;
  nlohmann::ordered_json scenario;  // Scenario::resolved, to name the keys behind a different hash
};

class RunFolder {
 public:
  enum class State {
    kNew,       // nothing is created until create() (or write_manifest)
    kResumed,   // DIR.partial of this configuration, locked by this process
    kComplete,  // DIR of this configuration: nothing to do
  };

  /// A folder written in one go (`vsgrasp merge`): DIR must be absent or, with `overwrite`, a vsgrasp
  /// folder (check_ours_to_replace); a stale DIR.partial of ours is replaced by create().
  static RunFolder fresh(const std::string& dir, bool overwrite);

  State state() const { return state_; }
  /// --resume found nothing to continue, so the command starts a new folder.
  bool nothing_to_resume() const { return nothing_to_resume_; }
  const std::filesystem::path& final_dir() const { return final_; }
  /// The folder to write into while the command is in progress.
  const std::filesystem::path& staging_dir() const { return staging_; }
  /// A per-episode sub-folder of the staging folder, e.g. episode_0003/, created on demand.
  std::filesystem::path episode_dir(int episode) const;
  /// The manifest of the interrupted start (null for a new folder, or a resumed one without it).
  const nlohmann::ordered_json& previous_manifest() const { return previous_manifest_; }

  /// Creates and locks DIR.partial; a stale one (ours, not being written) is removed first. Throws
  /// ScenarioError naming the folder when it cannot be created or another process is writing it.
  void create();
  /// A new folder: creates it unless create() did, and writes manifest.json. A resumed one: refuses a
  /// different GL renderer (images, hence trajectories, could differ) and appends this start, with
  /// `episodes_done`, to the manifest's "resumes" (a resumed folder without a manifest gets a new one).
  void write_manifest(const ManifestInputs& inputs, std::size_t episodes_done);
  /// Replaces DIR by the staging folder (atomic rename on one file system). A DIR that appeared while the
  /// command ran is left alone: std::runtime_error, the output stays in DIR.partial.
  void commit();

 private:
  friend RunFolder open_run_folder(const FolderRequest&, const FolderKind&, const FolderConfiguration&);
  RunFolder(std::filesystem::path final_dir, bool overwrite);

  std::filesystem::path final_, staging_;
  bool overwrite_ = false;
  State state_ = State::kNew;
  bool nothing_to_resume_ = false;
  bool created_ = false;
  nlohmann::ordered_json previous_manifest_;
  FolderLock lock_;  // on the staging folder while this process looks into or writes it
};

/// Decides what to do with the folder of `request`, with DIR.partial (if any) locked first: nothing in it
/// is looked at, kept or removed while another process writes it. Refusals (ScenarioError, exit 2, naming
/// the folder and the fix; nothing is changed):
/// - without --resume or --overwrite: an existing DIR, or any DIR.partial (an interrupted folder of this
///   kind is named with how to continue it);
/// - with --resume: a complete DIR of another configuration; a resumable DIR.partial beside a complete
///   DIR; a DIR.partial whose record has another configuration (every differing key is listed) or that
///   is not an interrupted folder of this kind (an empty one is reused: killed before its record);
/// - with --overwrite: a DIR or DIR.partial that is not a vsgrasp output folder.
/// What a resumed folder keeps is the kind's own: results_log.h for a run, training_checkpoint.h for a
/// training.
RunFolder open_run_folder(const FolderRequest& request, const FolderKind& kind,
                          const FolderConfiguration& configuration);

/// The refusals of open_run_folder alone, keeping, removing or creating nothing: `vsgrasp sweep` checks
/// its points' folders before the first one runs.
void check_run_folder(const FolderRequest& request, const FolderKind& kind,
                      const FolderConfiguration& configuration);

}  // namespace vsgrasp::runs
