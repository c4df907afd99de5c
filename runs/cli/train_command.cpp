#include "runs/cli/train_command.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "common/provenance.h"
#include "runs/batch/folder_lock.h"
#include "runs/batch/output_paths.h"
#include "runs/batch/run_manifest.h"
#include "runs/batch/run_output.h"
#include "runs/cli/cli_checks.h"
#include "runs/controllers/arm_checks.h"
#include "runs/controllers/firl_episode_controller.h"
#include "runs/controllers/firl_settings.h"
#include "runs/episode/episode_runner.h"
#include "runs/report/learning_curve.h"
#include "runs/scenario/episode_setup.h"
#include "runs/scenario/scenario.h"
#include "runs/scenario/scenario_error.h"
#include "runs/scenario/scenario_overrides.h"
#include "runs/scenario/scenario_warnings.h"
#include "runs/scenario/scenario_yaml.h"
#include "runs/scenario/seeding.h"
#include "sim/render/renderer.h"
#include "sim/urdf_model.h"

namespace vsgrasp::runs {
namespace {

namespace fs = std::filesystem;

struct TrainArgs {
  std::string scenario_file;
  std::vector<std::string> sets;  // --set KEY=VALUE, in order
  std::string rule;               // empty: the scenario's controller.firl.rule
  int episodes = 100;
  std::uint64_t seed = 1;
  std::string out_dir;
  std::string init_weights;
  bool resume = false;
  bool overwrite = false;
};

// Files of a training folder (written to DIR.partial/ until the last episode, then renamed to DIR/).
constexpr const char* kState = "train_state.json";  // the checkpoint: episode, file sizes, weights file
constexpr const char* kCurve = "learning_curve.csv";
constexpr const char* kResults = "results.jsonl";

/// What identifies a training: resuming with other settings would silently mix two configurations.
nlohmann::ordered_json identity(const TrainArgs& a, const Scenario& s, const std::string& rule) {
  nlohmann::ordered_json id = {{"scenario_file", s.file}, {"scenario_hash", file_hash(s.file)}};
  // every key as trained (--set and defaults included): `--set k=6` and `k=6.0` are one training
  id["scenario_resolved_hash"] = scenario_hash(s);
  id["rule"] = rule;
  id["episodes"] = a.episodes;
  id["seed"] = a.seed;
  id["init"] = a.init_weights;
  id["init_hash"] = file_hash(a.init_weights);
  id["critic_hash"] = file_hash(firl_critic_path());
  id["binary_hash"] = binary_hash();  // a resume with another build would mix two programs' episodes
  return id;
}

/// "\n  item: A in WHERE, B in this command" for every identity item and scenario key where a saved
/// training (train_state.json or summary.json: identity, scenario_resolved) differs from this command.
std::string training_differences(const nlohmann::ordered_json& saved, const std::string& where,
                                 const nlohmann::ordered_json& id, const Scenario& scenario) {
  std::string text;
  for (const auto& d : identity_differences(saved["identity"], where, id, "this command")) text += "\n  " + d;
  if (saved.contains("scenario_resolved"))
    for (const auto& d :
         scenario_differences(saved["scenario_resolved"], where, scenario.resolved, "this command"))
      text += "\n  " + d;
  return text;
}

void append_and_sync(const fs::path& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "ab");
  if (!f) throw std::runtime_error("cannot append to " + path.string());
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  std::fclose(f);
  if (!ok) throw std::runtime_error("cannot append to " + path.string());
}

std::string clock_text(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  return buf;
}

void train(const TrainArgs& args) {
  // everything is checked before any output exists
  std::vector<ScenarioOverride> overrides;
  for (const auto& s : args.sets) overrides.push_back(parse_override(s));
  Scenario scenario = load_scenario(args.scenario_file, overrides);
  validate(scenario);
  warn_about(scenario);
  check_scenario_against_arm(scenario, "");
  RunOptions options;
  options.controller = "firl";
  options.rule = args.rule;
  options.write_trajectory = false;
  const std::string rule = firl_rule(scenario, options);
  const fs::path final_dir =
      output_folder_path(args.out_dir.empty() ? "out/train_" + rule : args.out_dir, "--out");
  const fs::path dir = final_dir.string() + ".partial";
  check_inputs_outside(final_dir, {{"--scenario", args.scenario_file}, {"--init", args.init_weights}});
  const nlohmann::ordered_json id = identity(args, scenario, rule);

  std::unique_ptr<learning::FirlLearner> learner = make_firl_learner(scenario, options, args.seed);
  if (!args.init_weights.empty()) {
    try {
      const learning::FirlWeights w = learning::load_weights(args.init_weights);
      learning::apply_weights(w, *learner, args.init_weights);
      check_firl_weights_fit(w, scenario, args.init_weights);
    } catch (const learning::WeightsFileError& e) {
      throw ScenarioError(std::string("--init: ") + e.what());
    }
  }
  for (int i = 0; i < args.episodes; ++i) draw_episode_setup(scenario, episode_seed(args.seed, i));

  // nothing in DIR.partial is looked at, kept or removed while another process writes it
  FolderLock lock;
  if (fs::is_directory(dir)) lock = FolderLock::lock_existing(dir);
  int first = 0;
  double wall_before = 0;
  std::vector<CurveRow> curve;
  std::string last_weights;  // the checkpoint's weights file, replaced after each episode
  // the checkpoint: the two files' lengths and the weights after `next` episodes (atomic replace)
  const auto write_state = [&](int next, const std::string& weights_file, double wall) {
    nlohmann::ordered_json st;
    st["identity"] = id;
    st["scenario_resolved"] = scenario.resolved;  // names the keys of a different scenario_resolved_hash
    st["next_episode"] = next;
    st["curve_bytes"] = fs::file_size(dir / kCurve);
    st["results_bytes"] = fs::file_size(dir / kResults);
    st["weights_file"] = weights_file;  // "" before the first episode: the initial net of (seed, --init)
    st["wall_s"] = wall;
    write_file_atomically(dir / kState, st.dump(2) + "\n");
  };
  bool fresh = !args.resume;
  if (args.resume && !fs::exists(dir / kState)) {
    if (fs::exists(final_dir)) {  // finished: this training (nothing to do) or another one
      nlohmann::ordered_json done =
          nlohmann::ordered_json::parse(std::ifstream(final_dir / "summary.json"), nullptr, false);
      if (!done.is_discarded() && done.contains("identity") && done["identity"] == id) {
        std::cerr << "vsgrasp train: " << final_dir.string()
                  << " already holds this training, complete; nothing to do\n";
        return;
      }
      const std::string text = !done.is_discarded() && done.contains("identity")  // which settings differ
                                   ? training_differences(done, final_dir.string(), id, scenario)
                                   : "";
      throw ScenarioError(
          "--resume: " + final_dir.string() +
          " exists and is not this training, finished (another command's, or not a training)" +
          (text.empty() ? std::string(": ") : ":" + text + "\n") + "choose another --out");
    }
    if (fs::exists(dir) && !fs::is_empty(dir))
      throw ScenarioError(
          "--resume: " + dir.string() + " holds no checkpoint (" + kState +
          "): it is not a training this command can continue; move it away or choose another --out");
    fresh = true;  // nothing to resume: start, so one command line serves the first start and every requeue
    std::cerr << "vsgrasp train: nothing to resume in " << dir.string() << "; starting the training\n";
  } else if (args.resume) {
    if (fs::exists(final_dir))
      throw ScenarioError("--resume: both " + final_dir.string() + " and " + dir.string() +
                          " exist; finishing the training would replace " + final_dir.string() +
                          ": move one of them away");
    nlohmann::ordered_json st;
    try {
      st = nlohmann::ordered_json::parse(std::ifstream(dir / kState));
    } catch (const std::exception& e) {
      throw ScenarioError("--resume: " + (dir / kState).string() + " is not valid JSON: " + e.what());
    }
    if (st["identity"] != id) {
      throw ScenarioError("--resume: " + dir.string() + " was started with other settings:" +
                          training_differences(st, dir.string(), id, scenario) +
                          "\nresume it with its own command (" + dir.string() +
                          "/train_state.json: identity), or start afresh with --overwrite");
    }
    first = st.value("next_episode", -1);
    if (first < 0 || first > args.episodes)
      throw ScenarioError("--resume: " + (dir / kState).string() + ": next_episode " + std::to_string(first) +
                          " is outside 0.." + std::to_string(args.episodes) + " (a damaged checkpoint)");
    wall_before = st["wall_s"].get<double>();
    // the two files may hold a partly appended episode beyond the recorded lengths, never less
    for (const auto& [file, key] : {std::pair{kCurve, "curve_bytes"}, std::pair{kResults, "results_bytes"}}) {
      const std::uintmax_t recorded = st[key].get<std::uintmax_t>();
      if (!fs::exists(dir / file) || fs::file_size(dir / file) < recorded)
        throw ScenarioError("--resume: " + (dir / file).string() +
                            " is shorter than the checkpoint recorded (" + std::to_string(recorded) +
                            " bytes): the checkpoint is damaged; start afresh with --overwrite");
    }
    fs::resize_file(dir / kCurve, st["curve_bytes"].get<std::uintmax_t>());
    fs::resize_file(dir / kResults, st["results_bytes"].get<std::uintmax_t>());
    last_weights = st["weights_file"].get<std::string>();
    if (!last_weights.empty()) {
      const std::string weights = (dir / last_weights).string();
      learning::apply_weights(learning::load_weights(weights), *learner, weights);
    }
    curve = read_learning_curve(dir / kCurve);
    std::cerr << "vsgrasp train: resuming " << dir.string() << " at episode " << first << "\n";
  } else {
    if (fs::exists(dir) && !args.overwrite)
      throw ScenarioError(
          fs::exists(dir / kState)
              ? dir.string() +
                    " holds an unfinished training (continue it with --resume, or start afresh "
                    "with --overwrite)"
              : dir.string() + " exists and is not an unfinished vsgrasp training (no " + kState +
                    "): move it away or choose another --out");
  }
  // DIR exists only without --resume here: RunOutput refuses it without --overwrite, or if it is not ours
  RunOutput output(final_dir, args.overwrite);
  output.adopt_lock(std::move(lock));
  if (fresh)
    output.begin();  // replaces a stale DIR.partial (ours) and creates it, locked
  else
    output.continue_staging();
  std::unique_ptr<render::Renderer> renderer;
  try {
    renderer = render::Renderer::create();
  } catch (...) {  // no EGL: a fresh training leaves nothing behind
    if (fresh) fs::remove_all(dir);
    throw;
  }
  if (fresh) {
    fs::create_directories(dir / "checkpoints");
    append_and_sync(dir / kCurve, learning_curve_header());
    append_and_sync(dir / kResults, "");
    write_state(0, "", 0.0);  // a kill in the first episode resumes from the start
  }

  std::vector<LearningSample> samples;
  FirlResources firl;
  firl.shared = learner.get();
  firl.curve = &samples;
  EpisodeResources resources;
  resources.renderer = renderer.get();
  resources.controller_batch = firl;           // the one learner of every episode
  const std::string commit = source_commit();  // at the start: the code that produces the weights
  const auto start = std::chrono::steady_clock::now();
  int successes = 0;
  for (int ep = first; ep < args.episodes; ++ep) {
    const learning::FirlWeights good = learning::weights_of(*learner);
    samples.clear();
    EpisodeResult r =
        run_episode(scenario, options, resources, ep, episode_seed(args.seed, ep), dir / "scratch");
    if (r.outcome == EpisodeOutcome::kLearnerDiverged)  // go on from the last good weights
      learning::apply_weights(good, *learner, "(last good weights)");
    successes += r.success();
    std::vector<CurveRow> rows;
    for (const auto& s : samples) rows.push_back({ep, s});
    curve.insert(curve.end(), rows.begin(), rows.end());
    append_and_sync(dir / kCurve, learning_curve_rows(rows));
    append_and_sync(dir / kResults, to_json(r).dump() + "\n");
    // checkpoint: the weights under a new name, then the state that points to them (atomic rename)
    char name[64];
    std::snprintf(name, sizeof name, "checkpoints/after_episode_%04d.weights", ep);
    learning::save_weights(firl_weights_to_save(*learner, scenario), (dir / name).string());
    const double wall =
        wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    write_state(ep + 1, name, wall);
    if (!last_weights.empty() && last_weights != name) fs::remove(dir / last_weights);
    last_weights = name;
    // progress
    const int done = ep + 1 - first;
    const double per = (wall - wall_before) / done;
    double recent = 0;
    for (const auto& s : samples) recent += s.err_px;
    std::cerr << "train " << rule << " episode " << std::setw(4) << ep + 1 << "/" << args.episodes << "  "
              << std::setw(16) << std::left << to_string(r.outcome) << std::right << "  steps "
              << learner->step_count() << "  mean e " << std::fixed << std::setprecision(2)
              << (samples.empty() ? 0.0 : recent / samples.size()) << " px  net share "
              << r.extra.value("net_share", 0.0) << "  elapsed " << clock_text(wall) << "  ETA "
              << clock_text(per * (args.episodes - ep - 1)) << std::defaultfloat << "\n";
  }
  // final artefacts, then the folder takes its final name
  learning::save_weights(firl_weights_to_save(*learner, scenario), (dir / "weights.ckpt").string());
  write_fig6(curve, dir / "fig6.png",
             "FIRL-DRNN training, rule " + rule + ", " + scenario.name + ", seed " +
                 std::to_string(args.seed) + " (paper Fig. 6)");
  const CurveFigures f = curve_figures(curve);
  const double wall =
      wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::ordered_json summary;
  summary["command"] = remembered_command_line();
  summary["commit"] = commit;
  summary["identity"] = id;
  summary["scenario"] = scenario.name;
  summary["sets"] = args.sets;  // the --set overrides as given
  // identity.scenario_hash is the file's bytes; this one is of every key as trained (--set and defaults
  // included), the hash `run` writes in manifest.json and `vsgrasp config` prints
  summary["scenario_resolved_hash"] = scenario_hash(scenario);
  summary["scenario_resolved"] = scenario.resolved;
  summary["wall_s"] = wall;
  summary["learning_steps"] = f.steps;
  summary["mean_err_first_10pct_px"] = f.first_mean_err_px;
  summary["mean_err_last_10pct_px"] = f.last_mean_err_px;
  summary["last_over_first"] = f.ratio;
  summary["final_max_abs_weight"] = learner->drnn().weights().cwiseAbs().maxCoeff();
  summary["successes_in_training_this_process"] = successes;
  write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");
  fs::remove(dir / kState);
  fs::remove_all(dir / "checkpoints");
  fs::remove_all(dir / "scratch");
  output.commit();  // a DIR that appeared meanwhile is left alone: exit 1, the output stays in DIR.partial
  std::cerr << std::defaultfloat << std::setprecision(3) << "vsgrasp train: " << f.steps
            << " learning steps, mean e first 10 % " << f.first_mean_err_px << " px -> last 10 % "
            << f.last_mean_err_px << " px (ratio " << f.ratio << "), wall " << clock_text(wall) << " -> "
            << final_dir.string() << "\n";
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand("train", "train the FIRL-DRNN learner over a batch of episodes");
  cmd->add_option("--scenario", args->scenario_file,
                  "scenario YAML (default: the built-in set-up: paper motion, lit scene with shadows, "
                  "one-colour cube, model detector)")
      ->check(kInputFile);
  cmd->add_option(
      "--set", args->sets,
      "override a scenario key, KEY=VALUE (repeatable), e.g. --set controller.firl.learning_rate=5e-4");
  cmd->add_option("--rule", args->rule, "learning rule (default: the scenario's controller.firl.rule)")
      ->check(CLI::IsMember({"paper", "srv"}));
  cmd->add_option("--episodes", args->episodes, "episodes")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "base seed (episode draws, initial weights, exploration noise)")
      ->check(kSeed)
      ->capture_default_str();
  cmd->add_option("--out", args->out_dir, "output folder (default out/train_<rule>)")->check(kNonEmpty);
  cmd->add_option("--init", args->init_weights, "start from this weights file instead of a fresh net")
      ->check(kInputFile);
  cmd->add_flag(
      "--resume", args->resume,
      "continue the unfinished training in OUT.partial (starts it when there is none; a finished OUT: "
      "nothing to do)");
  cmd->add_flag("--overwrite", args->overwrite, "replace an existing output folder");
  cmd->callback([args] { train(*args); });
}

}  // namespace vsgrasp::runs
