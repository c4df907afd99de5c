#include "runs/controllers/firl_settings.h"

#include <charconv>
#include <filesystem>
#include <iostream>

#include "common/assets_dir.h"
#include "learning/fuzzy_critic.h"
#include "runs/controllers/firl_servo.h"
#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace {

std::string where(const Scenario& s) { return s.source(); }

std::string shortest(double v) {  // the shortest text that reads back as v
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

std::string firl_rule(const Scenario& scenario, const RunOptions& options) {
  return options.rule.empty() ? scenario.controller.firl.rule : options.rule;
}

learning::FirlConfig firl_config(const Scenario& scenario, const RunOptions& options) {
  const FirlSpec& f = scenario.controller.firl;
  learning::FirlConfig c;
  c.net.n_units = f.n_units;
  c.net.n_inputs = firl_input_count(firl_velocity_inputs(scenario));
  c.net.n_outputs = control::kNumArmJoints;  // the RV-M2's 5 joints
  c.rule = learning::learning_rule_from_string(firl_rule(scenario, options));
  c.learning_rate = f.learning_rate;
  c.initial_weight_stddev = f.init_weight_std;
  c.zero_output_rows = true;  // outputs start at 0: an untrained net does not throw the cube out of view
  c.max_abs_weight = f.max_abs_weight;
  c.frozen = options.freeze;
  c.reinforcement_scale = f.reinforcement_scale;
  // unset: the rule's own. The paper rule learns with a delay of 5 frames and not with 1 (docs/firl.md,
  // "The paper rule, studied"); srv learns with 1
  c.credit_delay_steps = f.credit_delay_steps > 0                   ? f.credit_delay_steps
                         : c.rule == learning::LearningRule::kPaper ? 5
                                                                    : 1;
  c.sigma_from_eq8 = f.sigma_schedule == "eq8";
  c.constant_sigma = f.sigma;
  if (c.rule == learning::LearningRule::kSrv) {
    // docs/design.md §8's recipe: noise on the output units, running baseline, clipped updates; sigma of
    // eq. (8) (shrinking as positive reinforcement accumulates in a servo segment) or constant
    c.sigma_schedule.sigma_min = f.sigma_min;
    c.sigma_schedule.sigma_max = f.sigma_max;
    c.noise_on_outputs_only = true;
    c.baseline_rate = f.baseline_rate;
    c.max_update_norm = f.max_update_norm > 0 ? f.max_update_norm : 0.01;
  } else {
    // eq. (8) (or a constant sigma) on every unit (eq. 7), clipped to [sigma_min, sigma_max]; eq. (13)
    // unclipped unless asked
    c.sigma_schedule.sigma_min = f.sigma_min;
    c.sigma_schedule.sigma_max = f.sigma_max;
    c.noise_on_outputs_only = false;
    if (f.max_update_norm > 0) c.max_update_norm = f.max_update_norm;
  }
  return c;
}

std::string firl_critic_path() { return assets_dir() + "/critic/firl_critic.fll"; }

std::string default_weights_path(const std::string& rule, bool velocity_inputs) {
  return assets_dir() + "/firl/" + rule + (velocity_inputs ? "_velocity" : "") + ".weights";
}

std::string firl_weights_path(const Scenario& scenario, const RunOptions& options) {
  return options.weights.empty()
             ? default_weights_path(firl_rule(scenario, options), firl_velocity_inputs(scenario))
             : options.weights;
}

control::Vector5d firl_output_speed_radps(const Scenario& scenario, const control::ArmKinematics& arm) {
  return scenario.controller.firl.output_speed_fraction * arm.max_speed_radps();
}

std::unique_ptr<learning::FirlLearner> make_firl_learner(const Scenario& scenario, const RunOptions& options,
                                                         std::uint64_t init_seed) {
  std::mt19937_64 rng(init_seed);
  try {
    return std::make_unique<learning::FirlLearner>(firl_config(scenario, options),
                                                   learning::FuzzyCritic::from_file(firl_critic_path()), rng);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(where(scenario) +
                        ": controller.firl: the learner refuses these settings: " + e.what());
  }
}

bool firl_velocity_inputs(const Scenario& scenario) {
  return scenario.controller.firl.inputs == "errors_and_velocity";
}

std::map<std::string, double> firl_adapter_settings(const Scenario& scenario) {
  const FirlSpec& f = scenario.controller.firl;
  std::map<std::string, double> a = {{"input_scale_px", f.input_scale_px},
                                     {"output_speed_fraction", f.output_speed_fraction}};
  if (firl_velocity_inputs(scenario)) a["velocity_scale_pxps"] = f.velocity_scale_pxps;
  return a;
}

learning::FirlWeights firl_weights_to_save(const learning::FirlLearner& learner, const Scenario& scenario) {
  learning::FirlWeights w = learning::weights_of(learner);
  w.adapter = firl_adapter_settings(scenario);
  return w;
}

void check_firl_weights_fit(const learning::FirlWeights& weights, const Scenario& scenario,
                            const std::string& source) {
  const double biggest = weights.weights.size() ? weights.weights.cwiseAbs().maxCoeff() : 0.0;
  if (biggest > scenario.controller.firl.max_abs_weight)
    throw ScenarioError("weights file " + source + " holds a weight of magnitude " + shortest(biggest) +
                        ", above " + where(scenario) + "'s controller.firl.max_abs_weight " +
                        shortest(scenario.controller.firl.max_abs_weight) +
                        " (every episode would end learner_diverged at its first step; raise the limit)");
  const auto mine = firl_adapter_settings(scenario);
  if (weights.adapter.empty()) {
    std::cerr << "vsgrasp: warning: weights file " << source
              << " (format 1) does not record the adapter settings it was trained with; this run uses "
                 "controller.firl.input_scale_px "
              << shortest(mine.at("input_scale_px")) << " and output_speed_fraction "
              << shortest(mine.at("output_speed_fraction"))
              << " (if the training used others, this is not the trained controller)\n";
    return;
  }
  for (const auto& [name, value] : weights.adapter)
    if (!mine.count(name))
      throw ScenarioError("weights file " + source + " records an adapter setting '" + name +
                          "' this vsgrasp does not know (written by a newer version?)");
  for (const auto& [name, value] : mine) {
    const auto it = weights.adapter.find(name);
    if (it == weights.adapter.end())
      throw ScenarioError("weights file " + source + " does not record controller.firl." + name +
                          " (retrain it with `vsgrasp train`)");
    if (it->second != value)
      throw ScenarioError("weights file " + source + " was trained with controller.firl." + name + ": " +
                          shortest(it->second) + ", but " + where(scenario) + " has " + shortest(value) +
                          " (set " + shortest(it->second) +
                          " as in the training, see the provenance file beside the weights, or train "
                          "weights for " +
                          shortest(value) + " with `vsgrasp train`)");
  }
}

learning::FirlWeights initial_firl_weights(const Scenario& scenario, const RunOptions& options,
                                           std::uint64_t seed) {
  auto learner = make_firl_learner(scenario, options, seed);
  if (options.weights == "untrained") return learning::weights_of(*learner);
  const std::string path = firl_weights_path(scenario, options);
  if (options.weights.empty() && !std::filesystem::exists(path))
    throw ScenarioError(
        "no shipped weights for rule " + firl_rule(scenario, options) +
        (firl_velocity_inputs(scenario) ? " with controller.firl.inputs errors_and_velocity" : "") + " (" +
        path +
        "): train them with `vsgrasp train` and pass --weights FILE, or run "
        "--weights untrained");
  try {
    const learning::FirlWeights w = learning::load_weights(path);
    learning::apply_weights(w, *learner, path);  // checks the shape
    check_firl_weights_fit(w, scenario, path);
    return w;
  } catch (const learning::WeightsFileError& e) {
    throw ScenarioError(std::string("--weights: ") + e.what());
  }
}

}  // namespace vsgrasp::runs
