// A training's checkpoint in its run folder (docs/firl.md): the training's layer on the run folder
// protocol, which has already decided new / resumed / complete and checked the identity. After every
// episode learning_curve.csv and results.jsonl grow by that episode, the weights go to checkpoints/ under
// a new name, and train_state.json, the training kind's record, is replaced atomically to point to them:
// the next episode, the two files' byte lengths, the weights file, the wall time so far. A kill at any
// point leaves a consistent checkpoint to resume from.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "runs/batch/run_folder.h"

namespace vsgrasp::runs {

class TrainingCheckpoint {
 public:
  /// A new training: creates the new `folder` (RunFolder::create), checkpoints/, learning_curve.csv with
  /// `curve_header`, an empty results.jsonl, held_out.csv with `held_out_text` (none when it is empty:
  /// no held-out evaluation), and the checkpoint before the first episode, so that a kill in the first
  /// episode resumes from the start.
  static TrainingCheckpoint start(RunFolder& folder, const FolderConfiguration& configuration,
                                  const std::string& curve_header, const std::string& held_out_text = {});
  /// The checkpoint of the resumed `folder`: refuses (ScenarioError) a next episode outside 0..`episodes`
  /// and files shorter than it recorded (a damaged checkpoint), and cuts the two files back to the
  /// recorded lengths (a partly appended episode goes).
  static TrainingCheckpoint resume(const RunFolder& folder, const FolderConfiguration& configuration,
                                   int episodes);

  int next_episode() const { return next_episode_; }
  double wall_s() const { return wall_s_; }
  /// The weights the checkpoint continues from; empty before the first episode (the initial net).
  std::filesystem::path weights_path() const;
  std::filesystem::path curve_path() const;
  /// held_out.csv; empty when the training evaluates on no held-out episodes.
  std::filesystem::path held_out_path() const;

  /// After `episode`: appends its curve rows and results line (flushed), has `save_weights` write the
  /// weights to a new file, then the checkpoint that points to them, and removes the previous weights.
  void record_episode(int episode, const std::string& curve_rows, const std::string& result_line,
                      const std::function<void(const std::filesystem::path&)>& save_weights, double wall_s);
  /// Appends an evaluation of the checkpoint's weights to held_out.csv (flushed), then the checkpoint
  /// that counts it. An evaluation cut short by a kill is simply run again on resume: it depends on the
  /// checkpoint's weights only.
  void record_held_out(const std::string& rows, double wall_s);
  /// The training is done: the checkpoint goes (train_state.json, checkpoints/) before the folder takes
  /// its final name.
  void finish();

 private:
  TrainingCheckpoint(std::filesystem::path dir, const FolderConfiguration& configuration);
  void write_state();

  std::filesystem::path dir_;  // the staging folder
  nlohmann::ordered_json identity_, scenario_;
  int next_episode_ = 0;
  bool held_out_ = false;     // held_out.csv is part of the checkpoint
  std::string weights_file_;  // relative to dir_; "" for the initial net of (seed, --init)
  double wall_s_ = 0;
};

}  // namespace vsgrasp::runs
