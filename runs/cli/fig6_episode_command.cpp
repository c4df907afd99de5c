#include "runs/cli/fig6_episode_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_file.h"
#include "common/provenance.h"
#include "runs/batch/output_paths.h"
#include "runs/batch/run_folder.h"
#include "runs/cli/cli_checks.h"
#include "runs/controllers/arm_checks.h"
#include "runs/controllers/firl_episode_controller.h"
#include "runs/controllers/firl_settings.h"
#include "runs/episode/episode_runner.h"
#include "runs/report/learning_curve.h"
#include "runs/report/line_chart.h"
#include "runs/report/png_file.h"
#include "runs/scenario/scenario_error.h"
#include "runs/scenario/scenario_overrides.h"
#include "runs/scenario/scenario_yaml.h"
#include "runs/scenario/seeding.h"
#include "sim/render/renderer.h"

namespace vsgrasp::runs {
namespace {

namespace fs = std::filesystem;

struct Fig6EpisodeArgs {
  std::string scenario_file;
  std::vector<std::string> sets;
  std::string rule, weights, out = "out/fig6_episode";
  std::uint64_t seed = 2026;
  bool overwrite = false;
};

// The paper's protocol: the net servoes from the first full view on. The search hands over to it at once
// (any error is below 1000 px), with no coarse approach, and the net never falls back to the coarse
// approach; the user's --set come after these.
const std::vector<std::string> kPaperProtocol = {"controller.servo_from_first_view=true",
                                                 "controller.coarse_to_track_px=1000",
                                                 "controller.firl.fallback_err_px=1000"};

struct StepFigures {
  double first_e = NAN, final_e = NAN, min_e = NAN;
  long long first_below_3px = -1;  // learning step (1-based) where e first is ≤ 3 px; -1: never
  double first_below_3px_s = NAN;
};

StepFigures step_figures(const std::vector<LearningSample>& s) {
  StepFigures f;
  if (s.empty()) return f;
  f.first_e = s.front().err_px;
  f.final_e = s.back().err_px;
  f.min_e = s.front().err_px;
  for (std::size_t i = 0; i < s.size(); ++i) {
    f.min_e = std::min(f.min_e, s[i].err_px);
    if (f.first_below_3px < 0 && s[i].err_px <= 3.0) {
      f.first_below_3px = static_cast<long long>(i) + 1;
      f.first_below_3px_s = s[i].time_s;
    }
  }
  return f;
}

/// e per learning step, the 3 px alignment line, and Fig. 7 below when the episode wrote it.
void write_figure(const std::vector<LearningSample>& samples, const fs::path& fig7, const fs::path& png,
                  const std::string& title) {
  Series e{"e (eq. 14) per learning step", {}, {}, cv::Scalar(160, 60, 0)};
  Series three{"3 px", {}, {}, cv::Scalar(60, 60, 200)};
  for (std::size_t i = 0; i < samples.size(); ++i) {
    e.x.push_back(static_cast<double>(i + 1));
    e.y.push_back(samples[i].err_px);
  }
  three.x = {1.0, static_cast<double>(samples.size())};
  three.y = {3.0, 3.0};
  // frames between two learning steps: the stage left the servo (face lost, coarse approach)
  std::vector<Band> away;
  int away_frames = 0;
  const double ts = samples.size() > 1 ? samples[1].time_s - samples[0].time_s : 0.0;
  const double width = std::max(1.0, samples.size() / 150.0);  // visible at any length
  for (std::size_t i = 1; i < samples.size(); ++i)
    if (samples[i].time_s - samples[i - 1].time_s > 1.5 * ts) {
      away_frames += static_cast<int>(std::lround((samples[i].time_s - samples[i - 1].time_s) / ts)) - 1;
      away.push_back({i + 0.5 - width, i + 0.5 + width, "", cv::Scalar(120, 200, 250)});
    }
  ChartSpec spec;
  spec.title = title;
  spec.x_label = away.empty() ? "learning step (one per camera frame of the servo run)"
                              : "learning step (orange: " + std::to_string(away_frames) +
                                    " frames without a full view, coarse approach)";
  spec.y_label = "image error e [px]";
  spec.width = 1000;
  spec.height = 360;
  cv::Mat chart = draw_line_chart(spec, {e, three}, away);
  // the last steps at their own scale: the small errors the first panel cannot show
  const std::size_t tail =
      std::min<std::size_t>(samples.size(), std::max<std::size_t>(50, samples.size() / 2));
  Series late = e;
  late.x.assign(e.x.end() - static_cast<std::ptrdiff_t>(tail), e.x.end());
  late.y.assign(e.y.end() - static_cast<std::ptrdiff_t>(tail), e.y.end());
  Series late_three = three;
  late_three.x = {late.x.front(), late.x.back()};
  spec.title = "the last " + std::to_string(tail) + " steps";
  cv::Mat panels;
  cv::vconcat(chart, draw_line_chart(spec, {late, late_three}, away), panels);
  const cv::Mat images = fs::exists(fig7) ? cv::imread(fig7.string()) : cv::Mat();
  if (!images.empty()) {
    cv::Mat scaled;
    cv::resize(images, scaled, cv::Size(panels.cols, images.rows * panels.cols / images.cols));
    cv::vconcat(panels, scaled, panels);
  }
  write_png_atomically(png, panels);
}

/// summary.json of the servo run: provenance, the protocol, the weights and the step figures.
nlohmann::ordered_json fig6_summary(const Fig6EpisodeArgs& args, const Scenario& scenario,
                                    const RunOptions& options, const std::string& weights,
                                    const EpisodeResult& r, const std::vector<LearningSample>& samples,
                                    const StepFigures& f) {
  const auto number = [](double v) {
    return std::isnan(v) ? nlohmann::ordered_json() : nlohmann::ordered_json(v);
  };
  nlohmann::ordered_json summary;
  summary["command"] = remembered_command_line();
  summary["commit"] = source_commit();
  summary["scenario"] = scenario.name;
  summary["scenario_resolved_hash"] = scenario_hash(scenario);
  summary["protocol_sets"] = kPaperProtocol;
  summary["sets"] = args.sets;
  summary["rule"] = firl_rule(scenario, options);
  summary["weights"] = weights;
  summary["seed"] = args.seed;
  summary["outcome"] = to_string(r.outcome);
  summary["learning_steps"] = samples.size();
  summary["first_e_px"] = number(f.first_e);
  summary["min_e_px"] = number(f.min_e);
  summary["final_e_px"] = number(f.final_e);
  summary["first_step_at_or_below_3px"] =
      f.first_below_3px < 0 ? nlohmann::ordered_json() : nlohmann::ordered_json(f.first_below_3px);
  summary["first_time_at_or_below_3px_s"] = number(f.first_below_3px_s);
  summary["episode"] = to_json(r);
  return summary;
}

void run_fig6_episode(const Fig6EpisodeArgs& args) {
  std::vector<ScenarioOverride> overrides;
  for (const auto& s : kPaperProtocol) overrides.push_back(parse_override(s));
  for (const auto& s : args.sets) overrides.push_back(parse_override(s));
  const Scenario scenario = load_checked_scenario(args.scenario_file, overrides, "", true);
  RunOptions options;
  options.controller = "firl";
  options.rule = args.rule;
  options.weights = args.weights;
  options.fig7 = true;
  const fs::path out = output_folder_path(args.out, "--out");
  check_inputs_outside(out, {{"--scenario", args.scenario_file},
                             {"--weights", args.weights == "untrained" ? "" : args.weights}});
  const std::uint64_t seed = episode_seed(args.seed, 0);  // the episode `run --seed S` runs first
  auto learner = make_firl_learner(scenario, options, seed);
  learning::apply_weights(initial_firl_weights(scenario, options, seed), *learner, "(initial weights)");
  RunFolder folder = RunFolder::fresh(out.string(), args.overwrite);
  folder.create();
  const fs::path dir = folder.staging_dir();
  const std::unique_ptr<render::Renderer> renderer = render::Renderer::create();
  std::vector<LearningSample> samples;
  FirlResources firl;
  firl.shared = learner.get();
  firl.curve = &samples;
  EpisodeResources resources;
  resources.renderer = renderer.get();
  resources.controller_batch = firl;
  fs::create_directories(dir / "episode_0000");
  const EpisodeResult r = run_episode(scenario, options, resources, 0, seed, dir / "episode_0000");
  if (samples.empty())
    throw ScenarioError("the episode ended " + to_string(r.outcome) +
                        " before the net's first learning step: there is no servo run to plot");

  std::vector<CurveRow> rows;
  for (const auto& s : samples) rows.push_back({0, s});
  write_file_atomically(dir / "fig6_episode.csv", learning_curve_header() + learning_curve_rows(rows));
  const std::string weights = firl_weights_path(scenario, options);
  char ts[32];
  std::snprintf(ts, sizeof ts, "%.4g", samples.size() > 1 ? samples[1].time_s - samples[0].time_s : 0.0);
  write_figure(samples, dir / "episode_0000" / "fig7.png", dir / "fig6_episode.png",
               "Fig. 6, one servo run: " + firl_rule(scenario, options) + ", " +
                   fs::path(weights).filename().string() + ", learning on, " + scenario.name + ", seed " +
                   std::to_string(args.seed) + ", a step every " + ts + " s");
  const StepFigures f = step_figures(samples);
  const nlohmann::ordered_json summary = fig6_summary(args, scenario, options, weights, r, samples, f);
  write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");
  folder.commit();
  std::cerr << "vsgrasp fig6-episode: " << samples.size() << " learning steps, e " << f.first_e
            << " px at the "
            << "first full view -> " << f.final_e << " px at the last step (min " << f.min_e
            << " px; <= 3 px "
            << (f.first_below_3px < 0 ? std::string("never")
                                      : "from step " + std::to_string(f.first_below_3px))
            << "), episode " << to_string(r.outcome) << " -> " << folder.final_dir().string() << "\n";
}

}  // namespace

void add_fig6_episode_command(CLI::App& app) {
  auto args = std::make_shared<Fig6EpisodeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "fig6-episode",
      "the paper's Fig. 6 from one servo run: one episode with learning on, the net servoing from the first "
      "full view, e per learning step (fig6_episode.png, .csv) with Fig. 7 below");
  cmd->add_option("--scenario", args->scenario_file, "scenario YAML (default: the built-in set-up)")
      ->check(kInputFile);
  cmd->add_option("--set", args->sets, "override a scenario key, KEY=VALUE (repeatable)");
  cmd->add_option("--rule", args->rule, "learning rule (default: the scenario's controller.firl.rule)")
      ->check(CLI::IsMember(learning_rule_choices()));
  cmd->add_option("--weights", args->weights,
                  "weights file (default: the shipped weights of the rule; untrained: a fresh net)");
  cmd->add_option("--seed", args->seed, "seed: the episode `vsgrasp run --seed` runs first")
      ->check(kSeed)
      ->capture_default_str();
  cmd->add_option("--out", args->out, "output folder")->check(kNonEmpty)->capture_default_str();
  cmd->add_flag("--overwrite", args->overwrite, "replace an existing output folder");
  cmd->callback([args] { run_fig6_episode(*args); });
}

}  // namespace vsgrasp::runs
