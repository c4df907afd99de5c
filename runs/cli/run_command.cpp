#include "runs/cli/run_command.h"

#include <algorithm>
#include <any>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "common/atomic_file.h"
#include "runs/batch/episode_pool.h"
#include "runs/batch/interrupt_notice.h"
#include "runs/batch/output_paths.h"
#include "runs/batch/results_log.h"
#include "runs/batch/run_folder.h"
#include "runs/batch/run_manifest.h"
#include "runs/batch/run_progress.h"
#include "runs/batch/run_summary.h"
#include "runs/cli/cli_checks.h"
#include "runs/controllers/arm_checks.h"
#include "runs/controllers/controller_registry.h"
#include "runs/controllers/episode_controller.h"
#include "runs/controllers/firl_settings.h"
#include "runs/report/video_writer.h"
#include "runs/scenario/episode_setup.h"
#include "runs/scenario/scenario_overrides.h"
#include "runs/scenario/seeding.h"

namespace vsgrasp::runs {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

/// A run with every input checked; nothing is written yet.
struct PreparedRun {
  Scenario scenario;
  std::any controller_batch;  // the controller kind's prepare_batch(), once for the batch
  Shard shard;
  std::vector<int> episodes;  // this shard's, in run order
  Json identity, header;
  std::string out;

  FolderConfiguration configuration() const { return {identity, shard, scenario.resolved}; }
};

// `warn`: print the scenario's warnings (once per batch: not in sweep's pre-check of its points)
PreparedRun prepare(const RunRequest& args, bool warn) {
  PreparedRun p;
  std::vector<ScenarioOverride> overrides;
  for (const auto& s : args.sets) overrides.push_back(parse_override(s));
  if (args.speed_mps >= 0) overrides.push_back({"motion.speed_mps", Json(args.speed_mps).dump()});
  p.scenario = load_checked_scenario(args.scenario_file, overrides, args.urdf_path, warn);
  const ControllerKind& kind = controller_kind(args.options.controller);
  if (args.options.video) find_video_encoder();  // now, not after the first episode (exit 1 if missing)
  check_learner_flags(kind, args.options);
  if (kind.prepare_batch) p.controller_batch = kind.prepare_batch(p.scenario, args.options, args.seed);
  const std::string resume =
      args.resume_dir.empty() ? "" : output_folder_path(args.resume_dir, "--resume").string();
  const std::string out = args.out_dir.empty() ? "" : output_folder_path(args.out_dir, "--out").string();
  if (!resume.empty() && !out.empty() && resume != out) {
    throw ScenarioError("--resume " + args.resume_dir + " and --out " + args.out_dir +
                        " name different folders: --resume DIR is the output folder; drop --out");
  }
  p.out = !resume.empty() ? resume : !out.empty() ? out : "out/" + p.scenario.name;
  std::vector<std::pair<std::string, std::string>> inputs = {{"--scenario", args.scenario_file},
                                                             {"--urdf", args.urdf_path}};
  if (kind.input_files)
    for (auto& f : kind.input_files(p.scenario, args.options)) inputs.push_back(std::move(f));
  check_inputs_outside(p.out, inputs);
  p.shard = args.shard.empty() ? Shard{} : parse_shard(args.shard);
  p.episodes = shard_episodes(args.first_episode, args.episodes, p.shard);
  // every episode's draws must succeed before anything is written
  for (const int e : p.episodes) draw_episode_setup(p.scenario, episode_seed(args.seed, e));
  p.identity =
      run_identity(p.scenario, args.options, args.seed, args.first_episode, args.episodes, args.urdf_path);
  p.header = summary_header(p.scenario, args.options, args.seed, args.first_episode);
  return p;
}

/// What a failed run leaves and how to finish it once the cause is fixed.
std::string kept_episodes_note(const RunFolder& folder, std::size_t finished, const std::string& out,
                               const RunRequest& args) {
  return std::to_string(finished) + (finished == 1 ? " finished episode is" : " finished episodes are") +
         " kept in " + folder.staging_dir().string() +
         "; once that is fixed, finish the run with the same command" +
         (args.resume_dir.empty() ? " plus --resume " + out : "") + " (nothing finished is run again)";
}

void print_timing(const Json& timing, const Json& parts) {
  if (!parts.contains("wall_s") || parts["wall_s"].get<double>() <= 0) return;
  const double w = parts["wall_s"].get<double>();
  std::cerr << std::fixed << std::setprecision(2) << "vsgrasp: real-time factor "
            << timing["real_time_factor"].get<double>() << " (" << timing["episodes_run"].get<int>()
            << " episodes, wall " << timing["wall_s"].get<double>() << " s, " << timing["jobs"].get<int>()
            << " jobs); episode wall time:";
  for (const char* k :
       {"physics_s", "render_s", "perception_s", "control_s", "logging_s", "export_s", "other_s"}) {
    const double v = parts.value(k, 0.0);
    std::cerr << " " << std::string(k, std::strlen(k) - 2) << " " << v << " s (" << std::setprecision(1)
              << 100.0 * v / w << " %)" << std::setprecision(2);
  }
  std::cerr << std::defaultfloat << "\n";
}

}  // namespace

std::string check_run_request(const RunRequest& args, bool check_folder) {
  const PreparedRun p = prepare(args, false);
  if (check_folder)
    check_run_folder({p.out, args.overwrite, !args.resume_dir.empty()}, run_kind(), p.configuration());
  return p.identity["scenario_hash"].get<std::string>();
}

Json run_batch(const RunRequest& args) {
  PreparedRun p = prepare(args, true);
  RunFolder folder =
      open_run_folder({p.out, args.overwrite, !args.resume_dir.empty()}, run_kind(), p.configuration());
  if (folder.state() == RunFolder::State::kComplete) {
    std::cerr << "vsgrasp: " << p.out << " already holds this run, complete; nothing to do\n";
    std::ifstream in(fs::path(p.out) / "summary.json");
    return Json::parse(in);
  }
  std::vector<std::string> lines;  // results.jsonl, in the run's episode order
  if (folder.state() == RunFolder::State::kResumed)
    lines = keep_finished_episodes(folder.staging_dir(), p.episodes);
  std::vector<int> remaining(p.episodes.begin() + static_cast<long>(lines.size()), p.episodes.end());
  const int jobs =
      std::min<int>(args.jobs == 0 ? usable_cores() : args.jobs, std::max<std::size_t>(1, remaining.size()));

  EpisodeJob job;
  job.scenario = &p.scenario;
  job.options = &args.options;
  job.base_seed = args.seed;
  job.urdf_path = args.urdf_path;
  job.controller_batch = &p.controller_batch;
  job.episode_dir = [&folder](int e) { return folder.episode_dir(e); };
  // the EGL contexts (one per worker); throws render::EglError (what to install or set) if none works
  EpisodePool pool(job, jobs);
  if (!args.quiet) std::cerr << "[render] " << pool.gl_info().value("summary", std::string()) << "\n";
  folder.write_manifest({p.identity, p.header, p.shard, &p.scenario, pool.jobs(), pool.gl_info()},
                        lines.size());

  Json summary, timing,
      parts = Json::object();  // parts: per-part wall time summed over this process's episodes
  // a failure from here on (a worker killed, the disk full, the folder read-only) keeps what is finished
  const auto keep_notice = [&] {
    set_interrupt_notice(kept_episodes_note(folder, lines.size(), p.out, args));
  };
  keep_notice();
  try {
    ResultsLog log(folder.staging_dir() / "results.jsonl");
    int successes = 0;
    for (const auto& l : lines) successes += Json::parse(l).value("success", false);
    RunProgress progress(static_cast<int>(p.episodes.size()), static_cast<int>(lines.size()), successes,
                         args.quiet);
    std::map<int, EpisodeReport> waiting;  // finished out of order, not yet in results.jsonl
    double sim_here = 0;
    const auto start = std::chrono::steady_clock::now();
    pool.run(remaining, [&](const EpisodeReport& r) {
      const Json result = Json::parse(r.line);
      progress.episode_done(r.episode, result.value("success", false), result.value("outcome", std::string()),
                            result.value("reason", std::string()));
      sim_here += result.value("sim_time_s", 0.0);
      for (const auto& [key, value] : r.timing.items())
        if (value.is_number()) parts[key] = parts.value(key, 0.0) + value.get<double>();
      waiting.emplace(r.episode, r);
      // results.jsonl keeps the run's episode order, whichever worker finished first
      while (lines.size() < p.episodes.size() && waiting.count(p.episodes[lines.size()])) {
        auto it = waiting.find(p.episodes[lines.size()]);
        log.append(it->second.line);
        lines.push_back(it->second.line);
        waiting.erase(it);
        keep_notice();
      }
    });
    progress.finish();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::vector<Json> results;
    for (const auto& l : lines) results.push_back(Json::parse(l));
    summary = summarise(p.header, results);
    write_file_atomically(folder.staging_dir() / "summary.json", summary.dump(2) + "\n");
    timing["wall_s"] = wall_s;
    timing["episodes_run"] = static_cast<int>(remaining.size());
    timing["jobs"] = pool.jobs();
    timing["real_time_factor"] = wall_s > 0 ? sim_here / wall_s : 0.0;
    parts.erase("real_time_factor");
    timing["episodes_total"] = parts;
    timing["camera"] = {{"width", p.scenario.camera.width}, {"height", p.scenario.camera.height}};
    write_file_atomically(folder.staging_dir() / "timing.json", timing.dump(2) + "\n");
    folder.commit();
    set_interrupt_notice("");
  } catch (const ScenarioError&) {
    throw;
  } catch (const RunInterrupted&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string(e.what()) + "\n  " +
                             kept_episodes_note(folder, lines.size(), p.out, args));
  }
  if (!args.quiet) print_timing(timing, parts);
  std::cerr << "vsgrasp: " << summary["successes"] << "/" << summary["episodes"] << " grasped ("
            << p.scenario.name << ", " << args.options.controller
            << (p.shard.count > 1 ? ", shard " + to_string(p.shard) : "") << ") -> "
            << folder.final_dir().string() << "\n";
  return summary;
}

void add_run_flags(CLI::App* cmd, RunRequest* args) {
  cmd->add_option("--predictor", args->options.predictor, "target predictor for closed-loop controllers")
      ->check(CLI::IsMember({"none", "kalman"}))
      ->capture_default_str();
  cmd->add_option("--scenario", args->scenario_file,
                  "scenario YAML (default: the built-in set-up: paper motion, lit scene with shadows, "
                  "one-colour cube, model detector)")
      ->check(kInputFile);
  cmd->add_option("--episodes", args->episodes, "number of episodes of the whole run (all shards)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option(
         "--first-episode", args->first_episode,
         "index of the first episode (split a run over processes: results depend only on seed and index)")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "base seed; episode seeds derive from (seed, index)")
      ->check(kSeed)
      ->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "worker processes, each with its own EGL context (0: one per core)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "no progress lines (warnings, errors and the final line only)");
  cmd->add_option("--urdf", args->urdf_path, "robot description (default assets/rvm2/rvm2.urdf)")
      ->check(kInputFile);
  cmd->add_option("--speed-mps", args->speed_mps, "override the cube speed (--set motion.speed_mps=X), m/s")
      ->check(kFiniteNumber & CLI::Range(0.0, 0.2));
  cmd->add_option("--frames", args->options.frames_every, "export every K-th camera frame as PNG (0: none)")
      ->check(CLI::Range(0, 1000000));
  cmd->add_flag("--video", args->options.video,
                "write episode_NNNN/eye.mp4 and overview.mp4: every camera frame with the overlays of "
                "--frames, H.264 at the camera rate (needs the ffmpeg program)");
  cmd->add_flag("--log-steps", args->options.log_steps, "log every physics step in trajectory.csv");
  cmd->add_flag("--fig7", args->options.fig7,
                "write episode_NNNN/fig7.png: first and last servoing frame (the paper's Fig. 7)");
  cmd->add_option("--rule", args->options.rule, "firl: learning rule (default: controller.firl.rule)")
      ->check(CLI::IsMember({"paper", "srv"}));
  cmd->add_option("--weights", args->options.weights,
                  "firl: weights file every episode starts from (default assets/firl/<rule>.weights; "
                  "'untrained': a fresh random net)")
      ->check(kWeightsFile);
  cmd->add_flag("--freeze", args->options.freeze, "firl: no weight updates and no exploration noise");
}

void add_run_options(CLI::App* cmd, RunRequest* args) {
  std::string kinds = "controller:";
  for (const auto& k : controller_kinds()) kinds += "\n  " + k.name + ": " + k.description;
  cmd->add_option("--controller", args->options.controller, kinds)
      ->check(CLI::IsMember(controller_names()))
      ->capture_default_str();
  cmd->add_option("--set", args->sets,
                  "override a scenario key, KEY=VALUE (repeatable), e.g. --set motion.speed_mps=0.02");
  cmd->add_option("--out", args->out_dir, "output folder (default out/<scenario name>)")->check(kNonEmpty);
  cmd->add_option("--resume", args->resume_dir,
                  "output folder of an interrupted run of the same command: redo only its unfinished "
                  "episodes (starts the run if the folder does not exist)")
      ->check(kNonEmpty);
  cmd->add_option(
      "--shard", args->shard,
      "i/N: run every N-th episode starting at the i-th (default: SLURM_ARRAY_TASK_ID minus "
      "SLURM_ARRAY_TASK_MIN / SLURM_ARRAY_TASK_COUNT, else 0/1); combine the shards with `vsgrasp merge`");
  cmd->add_flag("--overwrite", args->overwrite, "replace an existing output folder (or an interrupted run)");
  add_run_flags(cmd, args);
}

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunRequest>();
  CLI::App* cmd = app.add_subcommand("run", "run a batch of grasping episodes");
  add_run_options(cmd, args.get());
  cmd->callback([args] {
    RunRequest request = *args;
    if (request.shard.empty()) request.shard = to_string(shard_from_environment());
    run_batch(request);
  });
}

RunRequest parse_run_request(const std::vector<std::string>& flags) {
  RunRequest request;
  CLI::App cmd{"run"};
  add_run_options(&cmd, &request);
  std::vector<std::string> reversed(flags.rbegin(), flags.rend());  // CLI11 takes the arguments last first
  try {
    cmd.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw ScenarioError(std::string(e.what()));
  }
  if (request.shard.empty()) request.shard = to_string(shard_from_environment());
  return request;
}

}  // namespace vsgrasp::runs
