// The FIRL controller's settings from a scenario and the run options: the learner's FirlConfig, the servo
// adapter's scaling, the critic and the weights it starts from (docs/firl.md).
#pragma once

#include <map>
#include <memory>
#include <string>

#include "control/arm_kinematics.h"
#include "learning/firl_learner.h"
#include "learning/weights_file.h"
#include "runs/scenario/run_options.h"
#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {

/// The rule in force: --rule, else controller.firl.rule.
std::string firl_rule(const Scenario& scenario, const RunOptions& options);
/// controller.firl.inputs: errors_and_velocity (16 net inputs) rather than the paper's errors (8).
bool firl_velocity_inputs(const Scenario& scenario);
/// The learner configuration (8 or 16 inputs, 5 outputs, the rule's recipe; docs/firl.md). frozen = --freeze.
learning::FirlConfig firl_config(const Scenario& scenario, const RunOptions& options);
/// assets/critic/firl_critic.fll.
std::string firl_critic_path();
/// assets/firl/<rule>.weights (the paper's inputs) or assets/firl/<rule>_velocity.weights.
std::string default_weights_path(const std::string& rule, bool velocity_inputs);
/// The weights a run starts from: --weights (a file or "untrained"), else the default file of the rule and
/// inputs in force.
std::string firl_weights_path(const Scenario& scenario, const RunOptions& options);

/// The per-joint speed that a net output of 1 commands [rad/s].
control::Vector5d firl_output_speed_radps(const Scenario& scenario, const control::ArmKinematics& arm);

/// The adapter settings a weights file records, so that weights meet the scaling they were trained with:
/// controller.firl.input_scale_px and output_speed_fraction (runs/controllers/firl_servo.h), by those names,
/// and velocity_scale_pxps with velocity inputs.
std::map<std::string, double> firl_adapter_settings(const Scenario& scenario);
/// The learner's weights with the scenario's adapter settings: what `train` saves.
learning::FirlWeights firl_weights_to_save(const learning::FirlLearner& learner, const Scenario& scenario);
/// Refuses weights trained with other adapter settings than the scenario's, or holding a weight above
/// controller.firl.max_abs_weight: ScenarioError (exit 2) naming `source`, the key, both values and the fix.
/// A file that records none (format 1) is accepted with a warning on stderr, since nothing can be checked.
void check_firl_weights_fit(const learning::FirlWeights& weights, const Scenario& scenario,
                            const std::string& source);

/// A learner built from the scenario (initial weights drawn from `init_seed`), checked and ready.
/// Throws ScenarioError naming the scenario file and the key for values the learner refuses.
std::unique_ptr<learning::FirlLearner> make_firl_learner(const Scenario& scenario, const RunOptions& options,
                                                         std::uint64_t init_seed);

/// The weights a run's episodes start from: the --weights file (default: the shipped file of the rule),
/// or a fresh net for "untrained". Loads and checks the file against the scenario's net and adapter
/// settings; throws ScenarioError (exit 2) naming the file and both shapes or values on a mismatch or a bad
/// file.
learning::FirlWeights initial_firl_weights(const Scenario& scenario, const RunOptions& options,
                                           std::uint64_t seed);

}  // namespace vsgrasp::runs
