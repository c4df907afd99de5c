#include "runs/api/env.h"

#include <stdexcept>

#include "control/pregrasp.h"
#include "runs/api/servo_stepper.h"
#include "runs/api/user_controllers.h"
#include "runs/batch/episode_pool.h"
#include "runs/controllers/arm_checks.h"
#include "runs/controllers/ibvs_episode_controller.h"
#include "runs/episode/episode_runner.h"
#include "runs/scenario/scenario_error.h"
#include "runs/scenario/scenario_overrides.h"
#include "runs/scenario/seeding.h"
#include "sim/render/renderer.h"

namespace vsgrasp::runs {
namespace {

EnvStep step_of(const std::optional<EpisodeResult>& result) {
  EnvStep out;
  out.result = result;
  if (result) {
    out.reward = result->success() ? 1.0 : 0.0;
    out.truncated = result->outcome == EpisodeOutcome::kTimeout;
    out.terminated = !out.truncated;
  }
  return out;
}

}  // namespace

// one episode of the full action mode and what it references (kept alive by frame_owner() copies)
struct Env::Session {
  Scenario scenario;
  RunOptions options;
  EpisodeResources resources;
  std::shared_ptr<Action> pending = std::make_shared<Action>();
  std::shared_ptr<Episode> episode;
};

Env::Env(const EnvConfig& config)
    : urdf_path_(config.urdf_path),
      arm_(config.urdf_path.empty() ? control::ArmKinematics::rvm2()
                                    : control::ArmKinematics::from_urdf_file(config.urdf_path)),
      camera_image_(config.camera_image),
      servo_actions_(config.servo_actions) {
  if (servo_actions_ && !camera_image_)
    throw ScenarioError("Env: the servo action mode servoes on the camera: it needs camera_image");
  std::vector<ScenarioOverride> overrides;
  for (const auto& s : config.sets) overrides.push_back(parse_override(s));
  scenario_ = load_checked_scenario(config.scenario_file, overrides, config.urdf_path, false);
  options_.write_trajectory = false;  // no files: the caller has the frames
  if (servo_actions_) {
    options_.controller = "ibvs";
    stepper_ = std::make_unique<ServoStepper>(scenario_, options_, urdf_path_);
  } else if (camera_image_) {
    renderer_ = quiet_renderer();
  }
}

Env::~Env() = default;

std::optional<EpisodeResult> Env::reset(std::optional<std::uint64_t> seed, int episode) {
  if (closed()) throw std::logic_error("Env.reset: the environment is closed");
  if (episode < 0) throw std::invalid_argument("Env.reset: episode " + std::to_string(episode) + " < 0");
  if (seed) {
    base_seed_ = *seed;
    episode_ = episode;
  } else {
    ++episode_;
  }
  const std::uint64_t episode_seed_value = episode_seed(base_seed_, static_cast<std::uint64_t>(episode_));
  std::optional<EpisodeResult> r;
  if (stepper_) {
    r = stepper_->start(episode_, episode_seed_value);
  } else {
    auto s = std::make_shared<Session>();
    s->scenario = scenario_;
    s->options = options_;
    s->resources.renderer = renderer_.get();
    s->resources.urdf_path = urdf_path_;
    s->resources.controller_override = [this, pending = s->pending,
                                        &scenario = s->scenario](const ControllerContext&) {
      return std::make_unique<ActionController>(
          scenario, arm_, [pending](const control::ControllerInput&) { return *pending; });
    };
    session_.reset();  // the previous episode's world first (its buffers live on in frame_owner() copies)
    s->episode =
        std::make_shared<Episode>(s->scenario, s->options, s->resources, episode_, episode_seed_value, "");
    session_ = s;
    r = s->episode->start();
  }
  started_ = true;
  ended_ = r.has_value();
  return r;
}

void Env::check_step(const char* what) const {
  if (closed()) throw std::logic_error(std::string(what) + ": the environment is closed");
  if (!started_) throw std::logic_error(std::string(what) + ": call reset() first");
  if (ended_) throw std::logic_error(std::string(what) + ": the episode has ended; call reset()");
}

EnvStep Env::step(const Action& action) {
  check_step("Env.step");
  if (stepper_) throw std::logic_error("Env.step: the servo action mode takes step_servo(joint speeds)");
  if (const std::string bad = action_error(action, arm_); !bad.empty())
    throw std::invalid_argument("action: " + bad);
  *session_->pending = action;
  const EnvStep out = step_of(session_->episode->advance());
  ended_ = out.result.has_value();
  return out;
}

EnvStep Env::step_servo(const control::Vector5d& qdot_radps) {
  check_step("Env.step_servo");
  if (!stepper_) throw std::logic_error("Env.step_servo: only in the servo action mode");
  control::ServoCommand command;
  command.qdot_radps = qdot_radps;
  if (const std::string bad = servo_command_error(command, arm_); !bad.empty())
    throw std::invalid_argument("action: " + bad);
  const EnvStep out = step_of(stepper_->step(qdot_radps));
  ended_ = out.result.has_value();
  return out;
}

bool Env::running() const { return started_ && !ended_ && !closed_; }

void Env::close() {
  session_.reset();
  stepper_.reset();
  renderer_.reset();
  closed_ = true;
}

const Episode& Env::current() const {
  if (closed()) throw std::logic_error("Env: the environment is closed");
  if (!started_) throw std::logic_error("Env: call reset() first");
  return stepper_ ? *stepper_->episode() : *session_->episode;
}

std::shared_ptr<const void> Env::frame_owner() const {
  if (stepper_) return stepper_->episode();
  return session_;
}

const std::uint8_t* Env::image_rgb() const {
  if (!camera_image_) throw std::logic_error("Env: no camera image (the environment renders no frames)");
  return current().frame().image.rgb.data();
}

std::string Env::face_status() const {
  const perception::CornerDetection& d = current().frame().detection;
  if (d.complete) return "found";
  return d.reason.empty() ? std::string("not_found") : std::string(d.reason);
}

const control::IbvsOutput& Env::servo_input() const {
  if (!stepper_) throw std::logic_error("Env.servo_input: only in the servo action mode");
  current();
  return stepper_->servo_input();
}

double Env::servo_time_s() const {
  if (!stepper_) throw std::logic_error("Env.servo_time_s: only in the servo action mode");
  return stepper_->servo_time_s();
}

const control::ControllerInput& Env::input() const { return current().input(); }
EpisodeTruth Env::truth() const { return current().truth(); }
GraspPhase Env::phase() const { return current().phase(); }
double Env::frame_period_s() const { return camera_frame_period_s(scenario_.camera); }

control::Corners2d Env::reference_corners_px() const {
  return control::reference_features(arm_, camera_intrinsics(scenario_.camera), cube_model(scenario_),
                                     grasp_stage_config(scenario_).approach_height_m)
      .px;
}

}  // namespace vsgrasp::runs
