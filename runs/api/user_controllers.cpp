#include "runs/api/user_controllers.h"

#include <utility>

#include "runs/controllers/command_check.h"
#include "runs/controllers/ibvs_episode_controller.h"
#include "runs/controllers/servo_summary.h"
#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace {

// the user's law behind a check of every command it gives
class CheckedServoLaw : public control::ServoLaw {
 public:
  CheckedServoLaw(std::unique_ptr<control::ServoLaw> law, const control::ArmKinematics& arm)
      : law_(std::move(law)), arm_(arm) {}
  control::ServoCommand command(const control::IbvsOutput& ibvs, double t_s) override {
    control::ServoCommand c = law_->command(ibvs, t_s);
    if (const std::string bad = servo_command_error(c, arm_); !bad.empty())
      throw ControllerError("servo law: " + bad);
    return c;
  }
  void pause(double t_s) override { law_->pause(t_s); }

 private:
  std::unique_ptr<control::ServoLaw> law_;
  control::ArmKinematics arm_;
};

// the grasp stage of ibvs with the user's law in place of the image-Jacobian step
class ServoLawController : public IbvsEpisodeController {
 public:
  ServoLawController(const ControllerContext& c, std::unique_ptr<control::ServoLaw> law)
      : IbvsEpisodeController(c.scenario, c.options, c.arm, c.intrinsics), law_(std::move(law), c.arm) {
    set_servo_law(&law_);
  }

 private:
  CheckedServoLaw law_;
};

ControllerKind user_kind(const ControllerInfo& info) {
  if (info.version.empty())
    throw ScenarioError("controller " + info.name + ": give it a version (it goes into the run's identity)");
  ControllerKind k;
  k.name = info.name;
  k.version = info.version;
  k.description = info.description.empty() ? "a user's controller" : info.description;
  return k;
}

}  // namespace

std::string servo_command_error(const control::ServoCommand& command, const control::ArmKinematics& arm) {
  if (command.kind != control::ServoCommand::Kind::kCommand) return "";
  return speed_command_error(command.qdot_radps, arm);
}

void register_servo_law(const ControllerInfo& info, ServoLawFactory make) {
  ControllerKind k = user_kind(info);
  k.make = [make = std::move(make)](const ControllerContext& c) -> std::unique_ptr<EpisodeController> {
    return std::make_unique<ServoLawController>(c, make(c));
  };
  k.add_summary = add_servo_summary;
  k.servo_stage = true;
  register_controller_kind(std::move(k));
}

void register_controller(const ControllerInfo& info, ControllerFactory make) {
  ControllerKind k = user_kind(info);
  k.make = std::move(make);
  register_controller_kind(std::move(k));
}

void register_action_controller(const ControllerInfo& info, ActionSourceFactory make) {
  ControllerKind k = user_kind(info);
  k.uses_predictor = false;
  k.make = [make = std::move(make)](const ControllerContext& c) -> std::unique_ptr<EpisodeController> {
    return std::make_unique<ActionController>(c.scenario, c.arm, make(c));
  };
  register_controller_kind(std::move(k));
}

}  // namespace vsgrasp::runs
