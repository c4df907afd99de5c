#include "runs/study/run_batch.h"

#include <algorithm>
#include <any>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>

#include "common/atomic_file.h"
#include "runs/batch/episode_pool.h"
#include "runs/batch/interrupt_notice.h"
#include "runs/batch/output_paths.h"
#include "runs/batch/results_log.h"
#include "runs/batch/run_folder.h"
#include "runs/batch/run_manifest.h"
#include "runs/batch/run_progress.h"
#include "runs/batch/run_summary.h"
#include "runs/controllers/arm_checks.h"
#include "runs/controllers/controller_registry.h"
#include "runs/controllers/episode_controller.h"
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

/// The output folder: --resume's, else --out's, else out/<scenario name>.
std::string output_folder(const RunRequest& args, const Scenario& scenario) {
  const std::string resume =
      args.resume_dir.empty() ? "" : output_folder_path(args.resume_dir, "--resume").string();
  const std::string out = args.out_dir.empty() ? "" : output_folder_path(args.out_dir, "--out").string();
  if (!resume.empty() && !out.empty() && resume != out) {
    throw ScenarioError("--resume " + args.resume_dir + " and --out " + args.out_dir +
                        " name different folders: --resume DIR is the output folder; drop --out");
  }
  return !resume.empty() ? resume : !out.empty() ? out : "out/" + scenario.name;
}

// `warn`: print the scenario's warnings (once per batch: not in sweep's pre-check of its points)
PreparedRun prepare(const RunRequest& args, bool warn) {
  check_request_fields(args);
  PreparedRun p;
  std::vector<ScenarioOverride> overrides;
  for (const auto& s : args.sets) overrides.push_back(parse_override(s));
  if (args.speed_mps >= 0) overrides.push_back({"motion.speed_mps", Json(args.speed_mps).dump()});
  p.scenario = load_checked_scenario(args.scenario_file, overrides, args.urdf_path, warn);
  const ControllerKind& kind = controller_kind(args.options.controller);
  if (args.options.video) find_video_encoder();  // now, not after the first episode (exit 1 if missing)
  check_learner_flags(kind, args.options);
  if (kind.prepare_batch) p.controller_batch = kind.prepare_batch(p.scenario, args.options, args.seed);
  p.out = output_folder(args, p.scenario);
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
         " kept in " + folder.staging_dir().string() + "; once that is fixed, " +
         (!args.resume_hint.empty()
              ? args.resume_hint
              : "finish the run with the same command" +
                    (args.resume_dir.empty() ? " plus --resume " + out : std::string())) +
         " (nothing finished is run again)";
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

/// The episodes of this process: results.jsonl in the run's episode order and the progress lines.
struct BatchEpisodes {
  const PreparedRun& run;
  RunFolder& folder;
  std::vector<std::string>& lines;  // results.jsonl so far
  const std::function<void()>& keep_notice;
  bool quiet = false;
  Json parts = Json::object();  // per-part wall time summed over this process's episodes
  double sim_s = 0;             // simulated time of this process's episodes
  double wall_s = 0;

  void run_all(EpisodePool& pool, const std::vector<int>& remaining) {
    ResultsLog log(folder.staging_dir() / "results.jsonl");
    int successes = 0;
    for (const auto& l : lines) successes += Json::parse(l).value("success", false);
    RunProgress progress(static_cast<int>(run.episodes.size()), static_cast<int>(lines.size()), successes,
                         quiet);
    std::map<int, EpisodeReport> waiting;  // finished out of order, not yet in results.jsonl
    const auto start = std::chrono::steady_clock::now();
    pool.run(remaining, [&](const EpisodeReport& r) {
      const Json result = Json::parse(r.line);
      progress.episode_done(r.episode, result.value("success", false), result.value("outcome", std::string()),
                            result.value("reason", std::string()));
      sim_s += result.value("sim_time_s", 0.0);
      for (const auto& [key, value] : r.timing.items())
        if (value.is_number()) parts[key] = parts.value(key, 0.0) + value.get<double>();
      waiting.emplace(r.episode, r);
      // results.jsonl keeps the run's episode order, whichever worker finished first
      while (lines.size() < run.episodes.size() && waiting.count(run.episodes[lines.size()])) {
        auto it = waiting.find(run.episodes[lines.size()]);
        log.append(it->second.line);
        lines.push_back(it->second.line);
        waiting.erase(it);
        keep_notice();
      }
    });
    progress.finish();
    wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  /// timing.json: this process's wall time, real-time factor and the episodes' parts.
  Json timing(int episodes_run, int jobs) {
    Json t;
    t["wall_s"] = wall_s;
    t["episodes_run"] = episodes_run;
    t["jobs"] = jobs;
    t["real_time_factor"] = wall_s > 0 ? sim_s / wall_s : 0.0;
    parts.erase("real_time_factor");
    t["episodes_total"] = parts;
    t["camera"] = {{"width", run.scenario.camera.width}, {"height", run.scenario.camera.height}};
    return t;
  }
};

/// The pool of workers for the remaining episodes (one EGL context each).
std::unique_ptr<EpisodePool> start_pool(const PreparedRun& p, const RunRequest& args, RunFolder& folder,
                                        const std::vector<int>& remaining) {
  const int jobs =
      std::min<int>(args.jobs == 0 ? usable_cores() : args.jobs, std::max<std::size_t>(1, remaining.size()));
  EpisodeJob job;
  job.scenario = &p.scenario;
  job.options = &args.options;
  job.base_seed = args.seed;
  job.urdf_path = args.urdf_path;
  job.controller_batch = &p.controller_batch;
  job.episode_dir = [&folder](int e) { return folder.episode_dir(e); };
  // throws render::EglError (what to install or set) if no EGL context works
  auto pool = std::make_unique<EpisodePool>(job, jobs);
  if (!args.quiet) std::cerr << "[render] " << pool->gl_info().value("summary", std::string()) << "\n";
  return pool;
}

}  // namespace

std::string check_run_request(const RunRequest& args, bool check_folder) {
  const PreparedRun p = prepare(args, false);
  if (check_folder)
    check_run_folder({p.out, args.overwrite, !args.resume_dir.empty()}, run_kind(), p.configuration());
  return p.identity["scenario_hash"].get<std::string>();
}

BatchResult run_batch(const RunRequest& args) {
  PreparedRun p = prepare(args, true);
  RunFolder folder =
      open_run_folder({p.out, args.overwrite, !args.resume_dir.empty()}, run_kind(), p.configuration());
  if (folder.state() == RunFolder::State::kComplete) {
    std::cerr << "vsgrasp: " << p.out << " already holds this run, complete; nothing to do\n";
    std::ifstream in(fs::path(p.out) / "summary.json");
    return {Json::parse(in), p.out};
  }
  std::vector<std::string> lines;  // results.jsonl, in the run's episode order
  if (folder.state() == RunFolder::State::kResumed)
    lines = keep_finished_episodes(folder.staging_dir(), p.episodes);
  const std::vector<int> remaining(p.episodes.begin() + static_cast<long>(lines.size()), p.episodes.end());
  const std::unique_ptr<EpisodePool> pool = start_pool(p, args, folder, remaining);
  folder.write_manifest(
      {p.identity, p.header, p.shard, &p.scenario, pool->jobs(), pool->gl_info(), args.bench}, lines.size());

  // a failure from here on (a worker killed, the disk full, the folder read-only) keeps what is finished
  const std::function<void()> keep_notice = [&] {
    set_interrupt_notice(kept_episodes_note(folder, lines.size(), p.out, args));
  };
  keep_notice();
  BatchEpisodes loop{p, folder, lines, keep_notice, args.quiet};
  Json summary, timing;
  try {
    loop.run_all(*pool, remaining);
    std::vector<Json> results;
    for (const auto& l : lines) results.push_back(Json::parse(l));
    summary = summarise(p.header, results);
    write_file_atomically(folder.staging_dir() / "summary.json", summary.dump(2) + "\n");
    timing = loop.timing(static_cast<int>(remaining.size()), pool->jobs());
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
  if (!args.quiet) print_timing(timing, loop.parts);
  std::cerr << "vsgrasp: " << summary["successes"] << "/" << summary["episodes"] << " grasped ("
            << p.scenario.name << ", " << args.options.controller
            << (p.shard.count > 1 ? ", shard " + to_string(p.shard) : "") << ") -> "
            << folder.final_dir().string() << "\n";
  return {summary, folder.final_dir().string()};
}

}  // namespace vsgrasp::runs
