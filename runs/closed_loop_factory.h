// Builds the closed-loop controllers (`--controller ibvs`, later `firl`) for an episode.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "control/arm_kinematics.h"
#include "runs/control_command.h"
#include "runs/firl_episode_controller.h"
#include "runs/run_options.h"
#include "runs/scenario.h"
#include "sim/render/scene.h"

namespace vsgrasp::runs {

/// Names of the closed-loop controllers this build provides.
std::vector<std::string> closed_loop_controllers();

/// A fresh controller for one episode. `firl` is needed for "firl" (the weights it starts from).
/// Throws ScenarioError for an unknown name or bad options.
std::unique_ptr<EpisodeController> make_closed_loop_controller(
    const std::string& name, const Scenario& scenario, const RunOptions& options,
    const control::ArmKinematics& arm, const render::Intrinsics& intrinsics, const FirlResources* firl,
    std::uint64_t episode_seed);

}  // namespace vsgrasp::runs
