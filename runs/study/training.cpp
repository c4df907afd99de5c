#include "runs/study/training.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "common/atomic_file.h"
#include "common/provenance.h"
#include "runs/batch/interrupt_notice.h"
#include "runs/batch/output_paths.h"
#include "runs/batch/run_folder.h"
#include "runs/batch/run_manifest.h"
#include "runs/batch/training_checkpoint.h"
#include "runs/controllers/arm_checks.h"
#include "runs/controllers/firl_episode_controller.h"
#include "runs/controllers/firl_settings.h"
#include "runs/episode/episode_runner.h"
#include "runs/report/held_out_curve.h"
#include "runs/report/learning_curve.h"
#include "runs/scenario/episode_setup.h"
#include "runs/scenario/scenario.h"
#include "runs/scenario/scenario_error.h"
#include "runs/scenario/scenario_overrides.h"
#include "runs/scenario/scenario_yaml.h"
#include "runs/scenario/seeding.h"
#include "runs/study/held_out_evaluation.h"
#include "runs/study/run_request.h"
#include "sim/render/renderer.h"

namespace vsgrasp::runs {
namespace {

namespace fs = std::filesystem;

/// A training with every input checked; nothing is written yet.
struct Training {
  Scenario scenario;
  RunOptions options;
  std::string rule;
  std::unique_ptr<learning::FirlLearner> learner;  // the one learner of every episode
  std::string dir;                                 // the output folder
  FolderConfiguration configuration;               // what the run folder must hold to be continued
  HeldOutSet held_out;
  int held_out_done = -1;  // training episodes of the last held-out evaluation recorded (-1: none)
};

/// Wall time of the training: the checkpoint's, plus this process's.
struct TrainingClock {
  double before_s = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double wall_s() const {
    return before_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

/// What identifies a training: resuming with other settings would silently mix two configurations.
nlohmann::ordered_json identity(const TrainRequest& a, const Scenario& s, const std::string& rule,
                                const HeldOutSet& held_out) {
  nlohmann::ordered_json id = {{"scenario_file", s.file}, {"scenario_hash", file_hash(s.file)}};
  // every key as trained (--set and defaults included): `--set k=6` and `k=6.0` are one training
  id["scenario_resolved_hash"] = scenario_hash(s);
  id["rule"] = rule;
  id["episodes"] = a.episodes;
  id["seed"] = a.seed;
  id["init"] = a.init_weights;
  id["init_hash"] = file_hash(a.init_weights);
  id["critic_hash"] = file_hash(firl_critic_path());
  id["held_out"] = held_out.every > 0 ? nlohmann::ordered_json{{"every", held_out.every},
                                                               {"episodes", held_out.episodes},
                                                               {"seed", held_out.seed}}
                                      : nlohmann::ordered_json();  // none
  id["binary_hash"] = binary_hash();  // a resume with another build would mix two programs' episodes
  return id;
}

/// Each field on its own (the command line's flags check the same first, with their own names).
void check_training_fields(const TrainRequest& r) {
  check_field_range("episodes", r.episodes, 1, kMaxEpisodes);
  if (r.eval_every != -1) check_field_range("eval_every", r.eval_every, 0, kMaxEpisodes);
  check_field_range("eval_episodes", r.eval_episodes, 1, kMaxHeldOutEpisodes);
  if (!r.rule.empty()) check_field_choice("rule", r.rule, learning_rule_choices());
  check_field_file("scenario", r.scenario_file);
  check_field_file("init", r.init_weights);
}

std::string clock_text(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  return buf;
}

/// Everything is checked before any output exists: scenario, rule, output folder, --init, the draws.
Training prepare_training(const TrainRequest& args) {
  check_training_fields(args);
  Training t;
  std::vector<ScenarioOverride> overrides;
  for (const auto& s : args.sets) overrides.push_back(parse_override(s));
  t.scenario = load_checked_scenario(args.scenario_file, overrides, "", true);
  t.options.controller = "firl";
  t.options.rule = args.rule;
  t.options.write_trajectory = false;
  t.rule = firl_rule(t.scenario, t.options);
  t.dir = output_folder_path(args.out_dir.empty() ? "out/train_" + t.rule : args.out_dir, "--out").string();
  check_inputs_outside(t.dir, {{"--scenario", args.scenario_file}, {"--init", args.init_weights}});
  // default: ten evaluations over a training of 20 episodes or more; none for a shorter (smoke) run
  t.held_out.every = args.eval_every >= 0 ? args.eval_every : (args.episodes >= 20 ? args.episodes / 10 : 0);
  t.held_out.episodes = args.eval_episodes;
  t.held_out.seed = args.eval_seed;
  if (t.held_out.every > 0 && args.eval_seed == args.seed)
    throw ScenarioError("--eval-seed " + std::to_string(args.eval_seed) +
                        " is the training's --seed: the held-out episodes would be episodes it trains on; "
                        "choose another --eval-seed (default " +
                        std::to_string(kDefaultHeldOutSeed) + ")");
  t.configuration = {identity(args, t.scenario, t.rule, t.held_out), Shard{}, t.scenario.resolved};
  t.learner = make_firl_learner(t.scenario, t.options, args.seed);
  if (!args.init_weights.empty()) {
    try {
      const learning::FirlWeights w = learning::load_weights(args.init_weights);
      learning::apply_weights(w, *t.learner, args.init_weights);
      check_firl_weights_fit(w, t.scenario, args.init_weights);
    } catch (const learning::WeightsFileError& e) {
      throw ScenarioError(std::string("--init: ") + e.what());
    }
  }
  for (int i = 0; i < args.episodes; ++i) draw_episode_setup(t.scenario, episode_seed(args.seed, i));
  if (t.held_out.every > 0)
    for (int i = 0; i < t.held_out.episodes; ++i)
      draw_episode_setup(t.scenario, episode_seed(t.held_out.seed, i));
  return t;
}

/// The checkpoint of a resumed training, with the learner's weights and the learning curve so far.
TrainingCheckpoint resume_training(const RunFolder& folder, Training& t, int episodes,
                                   std::vector<CurveRow>& curve) {
  TrainingCheckpoint checkpoint = TrainingCheckpoint::resume(folder, t.configuration, episodes);
  const std::string weights = checkpoint.weights_path().string();
  try {
    if (!weights.empty()) learning::apply_weights(learning::load_weights(weights), *t.learner, weights);
    curve = read_learning_curve(checkpoint.curve_path());
    if (t.held_out.every > 0) {
      if (checkpoint.held_out_path().empty())
        throw CurveFileError(
            "the checkpoint records no held_out.csv, although this training evaluates on "
            "held-out episodes");
      const auto rows = read_held_out(checkpoint.held_out_path());
      t.held_out_done = rows.empty() ? -1 : rows.back().after_episodes;
    }
  } catch (const std::runtime_error& e) {  // a weights file or learning curve cut short or overwritten
    throw ScenarioError(std::string("--resume: ") + e.what() + "\n  the checkpoint in " +
                        folder.staging_dir().string() +
                        " is damaged; start the training afresh with --overwrite (the same command gives "
                        "the same weights)");
  }
  std::cerr << "vsgrasp train: resuming " << folder.staging_dir().string() << " at episode "
            << checkpoint.next_episode() << "\n";
  return checkpoint;
}

void print_progress(const Training& t, int episode, int episodes, const EpisodeResult& r,
                    const std::vector<LearningSample>& samples, double wall_s, double per_episode_s) {
  double sum = 0;
  for (const auto& s : samples) sum += s.err_px;
  std::cerr << "train " << t.rule << " episode " << std::setw(4) << episode + 1 << "/" << episodes << "  "
            << std::setw(16) << std::left << to_string(r.outcome) << std::right << "  steps "
            << t.learner->step_count() << "  mean e " << std::fixed << std::setprecision(2)
            << (samples.empty() ? 0.0 : sum / samples.size()) << " px  net share "
            << r.extra.value("net_share", 0.0) << "  elapsed " << clock_text(wall_s) << "  ETA "
            << clock_text(per_episode_s * (episodes - episode - 1)) << std::defaultfloat << "\n";
}

/// The held-out evaluation after `done` training episodes, when it is due and not yet recorded.
void evaluate_if_due(Training& t, int done, int episodes, TrainingCheckpoint& checkpoint,
                     render::Renderer& renderer, const fs::path& dir, const TrainingClock& clock) {
  if (!t.held_out.due(done, episodes) || done <= t.held_out_done) return;
  const HeldOutRow row =
      evaluate_held_out(t.scenario, t.options, *t.learner, t.held_out, renderer, done, dir / "scratch");
  checkpoint.record_held_out(held_out_row_text(row), clock.wall_s());
  t.held_out_done = done;
  std::cerr << "train " << t.rule << " held-out after " << done << " episodes (" << row.learning_steps
            << " steps): grasped " << row.grasped << "/" << row.episodes << ", mean e " << std::fixed
            << std::setprecision(2) << row.mean_e_px << " px over " << row.servo_steps << " servoing frames"
            << std::defaultfloat << "\n";
}

/// The episodes from the checkpoint's on, each continuing the one learner, with a checkpoint after each;
/// returns the successes among them.
int run_training_episodes(Training& t, const TrainRequest& args, const fs::path& dir,
                          TrainingCheckpoint& checkpoint, render::Renderer& renderer,
                          const TrainingClock& clock, std::vector<CurveRow>& curve) {
  std::vector<LearningSample> samples;
  FirlResources firl;
  firl.shared = t.learner.get();
  firl.curve = &samples;
  EpisodeResources resources;
  resources.renderer = &renderer;
  resources.controller_batch = firl;
  const int first = checkpoint.next_episode();
  int successes = 0;
  for (int ep = first; ep < args.episodes; ++ep) {
    evaluate_if_due(t, ep, args.episodes, checkpoint, renderer, dir, clock);
    const learning::FirlWeights good = learning::weights_of(*t.learner);
    samples.clear();
    EpisodeResult r =
        run_episode(t.scenario, t.options, resources, ep, episode_seed(args.seed, ep), dir / "scratch");
    if (r.outcome == EpisodeOutcome::kLearnerDiverged)  // go on from the last good weights
      learning::apply_weights(good, *t.learner, "(last good weights)");
    successes += r.success();
    std::vector<CurveRow> rows;
    for (const auto& s : samples) rows.push_back({ep, s});
    curve.insert(curve.end(), rows.begin(), rows.end());
    const auto save_weights = [&](const fs::path& file) {
      learning::save_weights(firl_weights_to_save(*t.learner, t.scenario), file.string());
    };
    checkpoint.record_episode(ep, learning_curve_rows(rows), to_json(r).dump() + "\n", save_weights,
                              clock.wall_s());
    set_interrupt_notice("the training's checkpoint after episode " + std::to_string(ep) + " is kept in " +
                         checkpoint.curve_path().parent_path().string() +
                         "; continue it with the same command plus --resume");
    const double wall = checkpoint.wall_s();
    print_progress(t, ep, args.episodes, r, samples, wall, (wall - clock.before_s) / (ep + 1 - first));
  }
  evaluate_if_due(t, args.episodes, args.episodes, checkpoint, renderer, dir, clock);
  return successes;
}

/// summary.json: provenance, the identity, the scenario as trained and the learning curve's figures.
nlohmann::ordered_json training_summary(const Training& t, const TrainRequest& args,
                                        const std::string& commit, const CurveFigures& f, double wall_s,
                                        int successes, const std::vector<HeldOutRow>& held_out) {
  nlohmann::ordered_json summary;
  summary["command"] = remembered_command_line();
  summary["commit"] = commit;
  summary["identity"] = t.configuration.identity;
  summary["scenario"] = t.scenario.name;
  summary["sets"] = args.sets;  // the --set overrides as given
  // identity.scenario_hash is the file's bytes; this one is of every key as trained (--set and defaults
  // included), the hash `run` writes in manifest.json and `vsgrasp config` prints
  summary["scenario_resolved_hash"] = scenario_hash(t.scenario);
  summary["scenario_resolved"] = t.scenario.resolved;
  summary["wall_s"] = wall_s;
  summary["learning_steps"] = f.steps;
  summary["mean_err_first_10pct_px"] = f.first_mean_err_px;
  summary["mean_err_last_10pct_px"] = f.last_mean_err_px;
  summary["last_over_first"] = f.ratio;
  summary["final_max_abs_weight"] = t.learner->drnn().weights().cwiseAbs().maxCoeff();
  summary["successes_in_training_this_process"] = successes;
  if (!held_out.empty()) {
    const auto row_json = [](const HeldOutRow& r) {
      return nlohmann::ordered_json{
          {"after_episodes", r.after_episodes},
          {"learning_steps", r.learning_steps},
          {"grasped", r.grasped},
          {"episodes", r.episodes},
          {"mean_e_px",
           std::isnan(r.mean_e_px) ? nlohmann::ordered_json() : nlohmann::ordered_json(r.mean_e_px)}};
    };
    const HeldOutRow &a = held_out.front(), &b = held_out.back();
    summary["held_out"] = {{"seed", t.held_out.seed},
                           {"every", t.held_out.every},
                           {"episodes", t.held_out.episodes},
                           {"initial", row_json(a)},
                           {"final", row_json(b)}};
    if (a.mean_e_px > 0 && !std::isnan(b.mean_e_px))
      summary["held_out"]["final_over_initial_mean_e"] = b.mean_e_px / a.mean_e_px;
  }
  return summary;
}

/// The final weights, Fig. 6 and summary.json; the checkpoint goes and the folder takes its final name.
nlohmann::ordered_json finish_training(const Training& t, const TrainRequest& args, RunFolder& folder,
                                       TrainingCheckpoint& checkpoint, const std::vector<CurveRow>& curve,
                                       const TrainingClock& clock, const std::string& commit, int successes) {
  const fs::path dir = folder.staging_dir();
  learning::save_weights(firl_weights_to_save(*t.learner, t.scenario), (dir / "weights.ckpt").string());
  write_fig6(curve, dir / "fig6.png",
             "FIRL-DRNN training, rule " + t.rule + ", " + t.scenario.name + ", seed " +
                 std::to_string(args.seed) + " (paper Fig. 6)");
  std::vector<HeldOutRow> held_out;
  if (t.held_out.every > 0) {
    held_out = read_held_out(checkpoint.held_out_path());
    write_learning_curve_png(
        held_out, curve, dir / "learning_curve.png",
        "rule " + t.rule + ", " + t.scenario.name + ", seed " + std::to_string(args.seed));
  }
  const CurveFigures f = curve_figures(curve);
  const double wall = clock.wall_s();
  const nlohmann::ordered_json summary = training_summary(t, args, commit, f, wall, successes, held_out);
  write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");
  checkpoint.finish();
  fs::remove_all(dir / "scratch");
  folder.commit();  // a DIR that appeared meanwhile is left alone: exit 1, the output stays in DIR.partial
  std::cerr << std::defaultfloat << std::setprecision(3) << "vsgrasp train: " << f.steps
            << " learning steps, mean e first 10 % " << f.first_mean_err_px << " px -> last 10 % "
            << f.last_mean_err_px << " px (ratio " << f.ratio << "), wall " << clock_text(wall) << " -> "
            << folder.final_dir().string() << "\n";
  return summary;
}

TrainResult run_training(const TrainRequest& args) {
  Training t = prepare_training(args);
  RunFolder folder = open_run_folder({t.dir, args.overwrite, args.resume}, training_kind(), t.configuration);
  if (folder.state() == RunFolder::State::kComplete) {
    std::cerr << "vsgrasp train: " << t.dir << " already holds this training, complete; nothing to do\n";
    std::ifstream in(fs::path(t.dir) / "summary.json");
    return {nlohmann::ordered_json::parse(in), t.dir};
  }
  if (folder.nothing_to_resume())  // one command line serves the first start and every requeue
    std::cerr << "vsgrasp train: nothing to resume in " << folder.staging_dir().string()
              << "; starting the training\n";
  std::vector<CurveRow> curve;
  std::optional<TrainingCheckpoint> resumed;
  if (folder.state() == RunFolder::State::kResumed)
    resumed = resume_training(folder, t, args.episodes, curve);
  const std::unique_ptr<render::Renderer> renderer = render::Renderer::create();  // no EGL: nothing written
  TrainingCheckpoint checkpoint =
      resumed ? std::move(*resumed)
              : TrainingCheckpoint::start(folder, t.configuration, learning_curve_header(),
                                          t.held_out.every > 0 ? held_out_header() : std::string());
  folder.write_manifest(
      {t.configuration.identity, nullptr, Shard{}, &t.scenario, 1, manifest_gl(renderer->info()), nullptr},
      static_cast<std::size_t>(checkpoint.next_episode()));
  const std::string commit = source_commit();  // at the start: the code that produces the weights
  const TrainingClock clock{checkpoint.wall_s()};
  const int successes =
      run_training_episodes(t, args, folder.staging_dir(), checkpoint, *renderer, clock, curve);
  nlohmann::ordered_json summary =
      finish_training(t, args, folder, checkpoint, curve, clock, commit, successes);
  set_interrupt_notice("");
  return {std::move(summary), folder.final_dir().string()};
}

}  // namespace

TrainResult train(const TrainRequest& request) { return run_training(request); }

}  // namespace vsgrasp::runs
