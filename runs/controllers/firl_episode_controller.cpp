#include "runs/controllers/firl_episode_controller.h"

#include "runs/controllers/firl_settings.h"
#include "runs/scenario/seeding.h"

namespace vsgrasp::runs {
namespace {

// the exploration noise's stream: from the episode seed, apart from the set-up draws
constexpr std::uint64_t kNoiseStream = 0x6669726c6e6f6973ULL;  // "firlnois"

}  // namespace

FirlEpisodeController::FirlEpisodeController(const Scenario& scenario, const RunOptions& options,
                                             const control::ArmKinematics& arm,
                                             const render::Intrinsics& intrinsics, const FirlResources& firl,
                                             std::uint64_t episode_seed)
    : own_(firl.shared ? nullptr : make_firl_learner(scenario, options, episode_seed)),
      learner_(firl.shared ? firl.shared : own_.get()),
      inner_(scenario, options, arm, intrinsics,
             options.predictor == "none" ? control::IbvsVariant::kPlain
                                         : control::IbvsVariant::kKalmanPrediction),
      curve_(firl.curve),
      rule_(firl_rule(scenario, options)),
      frozen_(options.freeze) {
  if (own_) learning::apply_weights(firl.initial, *own_, "(run's initial weights)");
  FirlServoSettings s;
  s.input_scale_px = scenario.controller.firl.input_scale_px;
  s.velocity_inputs = firl_velocity_inputs(scenario);
  s.velocity_scale_pxps = scenario.controller.firl.velocity_scale_pxps;
  s.output_speed_radps = firl_output_speed_radps(scenario, arm);
  s.fallback_err_px = scenario.controller.firl.fallback_err_px;
  servo_ = std::make_unique<FirlServo>(*learner_, s, splitmix64(episode_seed ^ kNoiseStream));
  inner_.set_servo_law(servo_.get());
}

FirlEpisodeController::~FirlEpisodeController() = default;

ControlCommand FirlEpisodeController::update(const control::ControllerInput& input) {
  const std::size_t before = servo_->samples().size();
  ControlCommand cmd = inner_.update(input);
  if (curve_)
    curve_->insert(curve_->end(), servo_->samples().begin() + static_cast<std::ptrdiff_t>(before),
                   servo_->samples().end());
  return cmd;
}

nlohmann::ordered_json FirlEpisodeController::metrics() const {
  nlohmann::ordered_json j = inner_.metrics();
  j["rule"] = rule_;
  j["frozen"] = frozen_;
  j["learning_steps"] = servo_->samples().size();
  double r = 0;
  for (const auto& s : servo_->samples()) r += s.reinforcement;
  j["mean_reinforcement"] = servo_->samples().empty() ? nlohmann::ordered_json()
                                                      : nlohmann::ordered_json(r / servo_->samples().size());
  j["net_segments"] = servo_->segments();
  j["net_fallbacks"] = servo_->fallbacks();
  return j;
}

}  // namespace vsgrasp::runs
