// A training's held-out evaluation (docs/firl.md): the net as it stands, frozen (no updates, no exploration
// noise), on a fixed set of episodes drawn from their own seed, which the training never runs.
#pragma once

#include <cstdint>
#include <filesystem>

#include "learning/firl_learner.h"
#include "runs/report/held_out_curve.h"
#include "runs/scenario/run_options.h"
#include "runs/scenario/scenario.h"
#include "sim/render/renderer.h"

namespace vsgrasp::runs {

struct HeldOutSet {
  int every = 0;           // evaluate after every `every` training episodes (0: never)
  int episodes = 10;       // held-out episodes per evaluation
  std::uint64_t seed = 0;  // their draws: episode_seed(seed, i), i < episodes
  /// An evaluation is due after `done` of `total` training episodes: at the start, every `every`, and at the
  /// end.
  bool due(int done, int total) const { return every > 0 && (done % every == 0 || done == total); }
};

/// Runs the held-out episodes with a frozen copy of `trained`'s weights; the learner itself is untouched.
HeldOutRow evaluate_held_out(const Scenario& scenario, const RunOptions& options,
                             const learning::FirlLearner& trained, const HeldOutSet& set,
                             render::Renderer& renderer, int after_episodes,
                             const std::filesystem::path& scratch_dir);

}  // namespace vsgrasp::runs
