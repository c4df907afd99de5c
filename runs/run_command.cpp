#include "runs/run_command.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "control/arm_kinematics.h"
#include "runs/cli_checks.h"
#include "runs/episode_plot.h"
#include "runs/episode_runner.h"
#include "runs/episode_setup.h"
#include "runs/firl_settings.h"
#include "runs/run_output.h"
#include "runs/scenario.h"
#include "runs/seeding.h"
#include "sim/urdf_model.h"

namespace vsgrasp::runs {
namespace {

struct RunArgs {
  std::string scenario_file;
  std::string out_dir;
  bool overwrite = false;
  int episodes = 10;
  int first_episode = 0;
  std::uint64_t seed = 1;
  std::string urdf_path;
  double speed_mps = -1;
  RunOptions options;
};

double median(std::vector<double> v) {
  if (v.empty()) return -1;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

nlohmann::ordered_json summarise(const Scenario& scenario, const RunArgs& args,
                                 const std::vector<EpisodeResult>& results) {
  int successes = 0;
  double sim_s = 0;
  std::map<std::string, int> outcomes;
  std::vector<double> grasp_times, final_errs, tracking_errs;
  for (const auto& r : results) {
    const auto number = [&](const char* key, std::vector<double>& to) {
      if (r.extra.contains(key) && r.extra[key].is_number()) to.push_back(r.extra[key].get<double>());
    };
    number("final_image_err_px", final_errs);
    number("median_tracking_err_px", tracking_errs);
    successes += r.success();
    sim_s += r.sim_time_s;
    ++outcomes[to_string(r.outcome)];
    if (r.success()) grasp_times.push_back(r.time_to_grasp_s);
  }
  nlohmann::ordered_json j;
  j["scenario"] = scenario.name;
  j["scenario_file"] = scenario.file;
  j["controller"] = args.options.controller;
  j["base_seed"] = args.seed;
  j["first_episode"] = args.first_episode;
  j["episodes"] = results.size();
  j["successes"] = successes;
  j["success_rate"] = results.empty() ? 0.0 : static_cast<double>(successes) / results.size();
  j["outcomes"] = outcomes;
  j["median_time_to_grasp_s"] =
      grasp_times.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(median(grasp_times));
  // closed-loop controllers: medians over the episodes that reached the descent / tracked
  if (!final_errs.empty() || !tracking_errs.empty()) {
    const auto med = [&](const std::vector<double>& v) {
      return v.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(median(v));
    };
    j["predictor"] = args.options.predictor;
    j["median_final_image_err_px"] = med(final_errs);
    j["median_tracking_err_px"] = med(tracking_errs);
  }
  if (args.options.controller == "firl") {
    std::vector<double> shares;
    for (const auto& r : results)
      if (r.extra.contains("net_share") && r.extra.value("servo_frames", 0) > 0)
        shares.push_back(r.extra["net_share"].get<double>());
    j["rule"] = firl_rule(scenario, args.options);
    j["weights"] = args.options.weights.empty() ? default_weights_path(firl_rule(scenario, args.options))
                                                : args.options.weights;
    j["frozen"] = args.options.freeze;
    j["median_net_share"] =
        shares.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(median(shares));
  }
  j["sim_time_s"] = sim_s;
  // no wall time here: it goes to stderr and timing.json, so summary.json is reproducible byte for byte
  return j;
}

void run(const RunArgs& args) {
  // validate everything before any output exists
  Scenario scenario = args.scenario_file.empty() ? default_scenario() : load_scenario(args.scenario_file);
  if (args.speed_mps >= 0) scenario.motion.speed_mps = {args.speed_mps, args.speed_mps};
  validate(scenario);
  RunOutput output(args.out_dir.empty() ? "out/" + scenario.name : args.out_dir, args.overwrite);
  check_run_options(args.options);
  if (!args.urdf_path.empty()) {
    sim::load_urdf(args.urdf_path);  // throws UrdfError naming the file and the problem
    control::ArmKinematics::from_urdf_file(args.urdf_path);
  }
  std::optional<FirlResources> firl;
  if (args.options.controller == "firl") {
    firl.emplace();
    firl->initial = initial_firl_weights(scenario, args.options, args.seed);  // exit 2 on a bad file
  } else if (!args.options.weights.empty() || args.options.freeze || !args.options.rule.empty()) {
    throw ScenarioError("--weights, --freeze and --rule apply to --controller firl only (got --controller " +
                        args.options.controller + ")");
  }
  // one EGL context for the whole run; throws render::EglError (what to install or set) if none works
  auto renderer = render::Renderer::create();
  EpisodeResources resources;
  resources.renderer = renderer.get();
  resources.urdf_path = args.urdf_path;
  resources.firl = firl ? &*firl : nullptr;

  // every episode's draws must succeed before anything is written
  for (int i = 0; i < args.episodes; ++i)
    draw_episode_setup(scenario, episode_seed(args.seed, args.first_episode + i));

  output.begin();
  std::ofstream results_file(output.staging_dir() / "results.jsonl");
  std::vector<EpisodeResult> results;
  nlohmann::ordered_json parts =
      nlohmann::ordered_json::object();  // per-part wall time summed over the episodes (episode timing.json)
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < args.episodes; ++i) {
    const int episode = args.first_episode + i;
    const std::uint64_t seed = episode_seed(args.seed, episode);
    EpisodeResult r =
        run_episode(scenario, args.options, resources, episode, seed, output.episode_dir(episode));
    results_file << to_json(r).dump() << "\n" << std::flush;
    write_file_atomically(output.episode_dir(episode) / "timing.json", r.timing.dump(2) + "\n");
    for (const auto& [key, value] : r.timing.items()) {
      if (value.is_number()) parts[key] = parts.value(key, 0.0) + value.get<double>();
    }
    write_episode_plot(output.episode_dir(episode) / "trajectory.csv",
                       output.episode_dir(episode) / "plot.png");
    results.push_back(r);
    const int successes =
        static_cast<int>(std::count_if(results.begin(), results.end(), [](auto& x) { return x.success(); }));
    std::cerr << "episode " << std::setw(4) << episode << "  [" << i + 1 << "/" << args.episodes << "]  "
              << std::setw(16) << std::left << to_string(r.outcome) << std::right << "  sim " << std::fixed
              << std::setprecision(1) << r.sim_time_s << " s, wall " << r.wall_s << " s   successes "
              << successes << "/" << i + 1 << (r.reason.empty() || r.success() ? "" : "   (" + r.reason + ")")
              << std::defaultfloat << "\n";
  }
  results_file.close();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto summary = summarise(scenario, args, results);
  write_file_atomically(output.staging_dir() / "summary.json", summary.dump(2) + "\n");
  nlohmann::ordered_json timing;
  timing["wall_s"] = wall_s;
  timing["real_time_factor"] = wall_s > 0 ? summary["sim_time_s"].get<double>() / wall_s : 0.0;
  parts.erase("real_time_factor");
  timing["episodes_total"] = parts;
  timing["camera"] = {{"width", scenario.camera.width}, {"height", scenario.camera.height}};
  write_file_atomically(output.staging_dir() / "timing.json", timing.dump(2) + "\n");
  output.commit();
  if (parts.contains("wall_s") && parts["wall_s"].get<double>() > 0) {
    const double w = parts["wall_s"].get<double>();
    std::cerr << std::fixed << std::setprecision(2) << "vsgrasp: real-time factor "
              << timing["real_time_factor"].get<double>() << " (sim " << summary["sim_time_s"].get<double>()
              << " s / wall " << wall_s << " s); episode wall time:";
    for (const char* k :
         {"physics_s", "render_s", "perception_s", "control_s", "logging_s", "export_s", "other_s"}) {
      const double v = parts.value(k, 0.0);
      std::cerr << " " << std::string(k, std::strlen(k) - 2) << " " << v << " s (" << std::setprecision(1)
                << 100.0 * v / w << " %)" << std::setprecision(2);
    }
    std::cerr << std::defaultfloat << "\n";
  }
  std::cerr << "vsgrasp: " << summary["successes"] << "/" << summary["episodes"] << " grasped ("
            << scenario.name << ", " << args.options.controller << ") -> " << output.final_dir().string()
            << "\n";
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "run a batch of grasping episodes");
  cmd->add_option("--controller", args->options.controller, "controller")
      ->check(CLI::IsMember(available_controllers()))
      ->capture_default_str();
  cmd->add_option("--predictor", args->options.predictor, "target predictor for closed-loop controllers")
      ->check(CLI::IsMember({"none", "kalman"}))
      ->capture_default_str();
  cmd->add_option("--scenario", args->scenario_file, "scenario YAML (default: built-in paper set-up)");
  cmd->add_option("--episodes", args->episodes, "number of episodes")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option(
         "--first-episode", args->first_episode,
         "index of the first episode (split a run over processes: results depend only on seed and index)")
      ->check(CLI::Range(0, 100000000))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "base seed; episode seeds derive from (seed, index)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--out", args->out_dir, "output folder (default out/<scenario name>)");
  cmd->add_option("--urdf", args->urdf_path, "robot description (default assets/rvm2/rvm2.urdf)");
  cmd->add_flag("--overwrite", args->overwrite, "replace an existing output folder");
  cmd->add_option("--speed-mps", args->speed_mps, "override the cube speed (motion.speed_mps), m/s")
      ->check(kFiniteNumber & CLI::Range(0.0, 0.2));
  cmd->add_option("--frames", args->options.frames_every, "export every K-th camera frame as PNG (0: none)")
      ->check(CLI::Range(0, 1000000));
  cmd->add_flag("--log-steps", args->options.log_steps, "log every physics step in trajectory.csv");
  cmd->add_flag("--fig7", args->options.fig7,
                "write episode_NNNN/fig7.png: first and last servoing frame (the paper's Fig. 7)");
  cmd->add_option("--rule", args->options.rule, "firl: learning rule (default: controller.firl.rule)")
      ->check(CLI::IsMember({"paper", "srv"}));
  cmd->add_option("--weights", args->options.weights,
                  "firl: weights file every episode starts from (default assets/firl/<rule>.weights; "
                  "'untrained': a fresh random net)");
  cmd->add_flag("--freeze", args->options.freeze, "firl: no weight updates and no exploration noise");
  cmd->callback([args] { run(*args); });
}

}  // namespace vsgrasp::runs
