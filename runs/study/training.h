// A FIRL training over a batch of episodes, with one learner whose weights persist across them
// (docs/firl.md): learning_curve.csv, results.jsonl, a checkpoint after every episode, weights.ckpt,
// fig6.png, the held-out evaluation (held_out.csv, learning_curve.png) and summary.json (with provenance).
// A resumed training ends with the same weights as an uninterrupted one.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vsgrasp::runs {

/// The held-out episodes' default base seed: the same set for every training, so curves compare.
inline constexpr std::uint64_t kDefaultHeldOutSeed = 9000;
inline constexpr int kMaxHeldOutEpisodes = 10000;

/// One training: what `vsgrasp train`'s flags say.
struct TrainRequest {
  std::string scenario_file;      // "" = the built-in scenario
  std::vector<std::string> sets;  // scenario overrides KEY=VALUE, in order
  std::string rule;               // "" = the scenario's controller.firl.rule
  int episodes = 100;
  std::uint64_t seed = 1;
  std::string out_dir;       // "" = out/train_<rule>
  std::string init_weights;  // "" = a fresh net
  bool resume = false;       // continue OUT.partial (start it when there is none)
  bool overwrite = false;
  int eval_every = -1;  // -1: a tenth of the episodes (none below 20 episodes); 0: never
  int eval_episodes = 10;
  std::uint64_t eval_seed = kDefaultHeldOutSeed;
};

/// What a finished training gives back.
struct TrainResult {
  nlohmann::ordered_json summary;  // summary.json
  std::string folder;              // the training's folder, under its final name
};

/// Runs, resumes or (when OUT holds it complete) finds the training. Throws ScenarioError for bad input
/// before anything is written, std::runtime_error for runtime failures (the checkpoint is kept).
TrainResult train(const TrainRequest& request);

}  // namespace vsgrasp::runs
