// A user's own controllers on the shipped harness: register one under a name before the command line is
// parsed (run_cli) or a batch is run (run_batch), and `--controller NAME` runs it with the same scenario,
// seeds, --jobs, judge and run folder as the shipped kinds. Three levels:
//   servo law   replaces only the image-Jacobian step of the grasp stage (track and visual descent); the
//               stage's search, coarse approach, descent, close, lift and hold stay (as firl does)
//   controller  a full EpisodeController: perception output and joint readings in, the joint command and
//               the gripper command out, its own grasp phases (as ibvs, firl and oracle are)
//   action      a function from each frame's input to an Action; the phases follow from the gripper
//               command and the lift (runs/api/action_controller.h)
// Every user controller's commands are checked (finite, within Table 1) before they are applied; an
// exception or a bad command ends that episode as controller_error, naming what was wrong.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "control/servo_law.h"
#include "runs/api/action_controller.h"
#include "runs/controllers/controller_registry.h"

namespace vsgrasp::runs {

/// What names a user's controller: `name` is the value of --controller (lower-case letters, digits, '_',
/// '-', '.'); `version` goes into the run's identity (a resume with another version is refused) and
/// summary.json; `description` is the line --help shows.
struct ControllerInfo {
  std::string name;
  std::string version = "0";
  std::string description;
};

using ServoLawFactory = std::function<std::unique_ptr<control::ServoLaw>(const ControllerContext&)>;
using ControllerFactory = std::function<std::unique_ptr<EpisodeController>(const ControllerContext&)>;
using ActionSourceFactory = std::function<ActionController::Source(const ControllerContext&)>;

/// Each throws ScenarioError for a shipped kind's name, a malformed one, or an empty version; registering a
/// name again replaces the earlier registration.
void register_servo_law(const ControllerInfo& info, ServoLawFactory make);
void register_controller(const ControllerInfo& info, ControllerFactory make);
void register_action_controller(const ControllerInfo& info, ActionSourceFactory make);

/// Why a servo law's command cannot be applied (a speed not finite or beyond Table 1), or "".
std::string servo_command_error(const control::ServoCommand& command, const control::ArmKinematics& arm);

}  // namespace vsgrasp::runs
