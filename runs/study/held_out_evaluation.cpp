#include "runs/study/held_out_evaluation.h"

#include <cmath>

#include "runs/controllers/firl_episode_controller.h"
#include "runs/controllers/firl_settings.h"
#include "runs/episode/episode_runner.h"
#include "runs/scenario/seeding.h"

namespace vsgrasp::runs {

HeldOutRow evaluate_held_out(const Scenario& scenario, const RunOptions& options,
                             const learning::FirlLearner& trained, const HeldOutSet& set,
                             render::Renderer& renderer, int after_episodes,
                             const std::filesystem::path& scratch_dir) {
  RunOptions frozen = options;
  frozen.freeze = true;
  auto learner = make_firl_learner(scenario, frozen, set.seed);  // frozen: σ = 0, the draw does not matter
  learning::apply_weights(learning::weights_of(trained), *learner, "(the training's weights)");
  std::vector<LearningSample> samples;
  FirlResources firl;
  firl.shared = learner.get();
  firl.curve = &samples;
  EpisodeResources resources;
  resources.renderer = &renderer;
  resources.controller_batch = firl;
  HeldOutRow row;
  row.after_episodes = after_episodes;
  row.learning_steps = trained.step_count();
  double sum = 0;
  for (int i = 0; i < set.episodes; ++i) {
    samples.clear();
    const EpisodeResult r =
        run_episode(scenario, frozen, resources, i, episode_seed(set.seed, i), scratch_dir);
    if (r.outcome == EpisodeOutcome::kLearnerDiverged)  // a frozen net diverges only on non-finite values
      learning::apply_weights(learning::weights_of(trained), *learner, "(the training's weights)");
    row.grasped += r.success();
    for (const auto& s : samples) sum += s.err_px;
    row.servo_steps += static_cast<long long>(samples.size());
  }
  row.episodes = set.episodes;
  row.mean_e_px = row.servo_steps ? sum / static_cast<double>(row.servo_steps) : std::nan("");
  return row;
}

}  // namespace vsgrasp::runs
