#include "runs/api/env.h"

#include <stdexcept>

#include "runs/batch/episode_pool.h"
#include "runs/controllers/arm_checks.h"
#include "runs/episode/episode_runner.h"
#include "runs/scenario/scenario_overrides.h"
#include "runs/scenario/seeding.h"
#include "sim/render/renderer.h"

namespace vsgrasp::runs {

// one episode and what it references (kept alive by frame_owner() copies)
struct Env::Session {
  Scenario scenario;
  RunOptions options;
  EpisodeResources resources;
  std::shared_ptr<Action> pending = std::make_shared<Action>();
  std::unique_ptr<Episode> episode;
  bool ended = false;
};

Env::Env(const EnvConfig& config)
    : urdf_path_(config.urdf_path),
      arm_(config.urdf_path.empty() ? control::ArmKinematics::rvm2()
                                    : control::ArmKinematics::from_urdf_file(config.urdf_path)),
      camera_image_(config.camera_image) {
  std::vector<ScenarioOverride> overrides;
  for (const auto& s : config.sets) overrides.push_back(parse_override(s));
  scenario_ = load_checked_scenario(config.scenario_file, overrides, config.urdf_path, false);
  options_.write_trajectory = false;  // no files: the caller has the frames
  if (camera_image_) renderer_ = quiet_renderer();
}

Env::~Env() = default;

std::optional<EpisodeResult> Env::reset(std::optional<std::uint64_t> seed) {
  if (closed()) throw std::logic_error("Env.reset: the environment is closed");
  if (seed) {
    base_seed_ = *seed;
    episode_ = 0;
  } else {
    ++episode_;
  }
  auto s = std::make_shared<Session>();
  s->scenario = scenario_;
  s->options = options_;
  s->resources.renderer = renderer_.get();
  s->resources.urdf_path = urdf_path_;
  s->resources.controller_override = [this, pending = s->pending, &scenario = s->scenario] {
    return std::make_unique<ActionController>(
        scenario, arm_, [pending](const control::ControllerInput&) { return *pending; });
  };
  session_.reset();  // the previous episode's world first (its buffers live on in frame_owner() copies)
  s->episode = std::make_unique<Episode>(s->scenario, s->options, s->resources, episode_,
                                         episode_seed(base_seed_, static_cast<std::uint64_t>(episode_)), "");
  session_ = s;
  std::optional<EpisodeResult> r = s->episode->start();
  s->ended = r.has_value();
  return r;
}

EnvStep Env::step(const Action& action) {
  if (closed()) throw std::logic_error("Env.step: the environment is closed");
  if (!session_) throw std::logic_error("Env.step: call reset() first");
  if (session_->ended) throw std::logic_error("Env.step: the episode has ended; call reset()");
  if (const std::string bad = action_error(action, arm_); !bad.empty())
    throw std::invalid_argument("action: " + bad);
  *session_->pending = action;
  EnvStep out;
  out.result = session_->episode->advance();
  if (out.result) {
    session_->ended = true;
    out.reward = out.result->success() ? 1.0 : 0.0;
    out.truncated = out.result->outcome == EpisodeOutcome::kTimeout;
    out.terminated = !out.truncated;
  }
  return out;
}

bool Env::running() const { return session_ && !session_->ended; }

void Env::close() {
  session_.reset();
  renderer_.reset();
  closed_ = true;
}

const Env::Session& Env::session() const {
  if (closed()) throw std::logic_error("Env: the environment is closed");
  if (!session_) throw std::logic_error("Env: call reset() first");
  return *session_;
}

const std::uint8_t* Env::image_rgb() const {
  if (!camera_image_) throw std::logic_error("Env: no camera image (the environment renders no frames)");
  return session().episode->frame().image.rgb.data();
}

std::string Env::face_status() const {
  const perception::CornerDetection& d = session().episode->frame().detection;
  if (d.complete) return "found";
  return d.reason.empty() ? std::string("not_found") : std::string(d.reason);
}

const control::ControllerInput& Env::input() const { return session().episode->input(); }
EpisodeTruth Env::truth() const { return session().episode->truth(); }
GraspPhase Env::phase() const { return session().episode->phase(); }
double Env::frame_period_s() const { return camera_frame_period_s(scenario_.camera); }

}  // namespace vsgrasp::runs
