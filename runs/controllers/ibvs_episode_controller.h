// The classical image-Jacobian servo as an episode controller (`vsgrasp run --controller ibvs`):
// ControllerInput (perception corners + joint readings, nothing else) -> Kalman predictor (--predictor
// kalman, the scenario's controller.variant) or none (--predictor none: the plain law) -> IbvsController ->
// grasp stage (control/grasp_stage.h) -> ControlCommand. Settings from the scenario's controller: and grasp:
// sections (docs/scenarios.md).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "control/grasp_stage.h"
#include "runs/controllers/episode_controller.h"
#include "runs/scenario/run_options.h"
#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {

/// The servo and grasp-stage settings a scenario and the run options select. frame_period_s: the camera
/// period (the Kalman filter's Ts). Throws ScenarioError for values the controller refuses.
control::IbvsConfig ibvs_config(const Scenario& scenario, const RunOptions& options, double frame_period_s);
control::GraspStageConfig grasp_stage_config(const Scenario& scenario);
/// The cube as the grasp stage knows it (cube.size_m).
control::CubeModel cube_model(const Scenario& scenario);

class IbvsEpisodeController : public EpisodeController {
 public:
  /// variant: the IBVS variant to run (default: the scenario's / --predictor's). A servo law set later
  /// (set_servo_law) replaces the IBVS command in track and visual descent.
  IbvsEpisodeController(const Scenario& scenario, const RunOptions& options,
                        const control::ArmKinematics& arm, const render::Intrinsics& intrinsics,
                        std::optional<control::IbvsVariant> variant = std::nullopt);
  void set_servo_law(control::ServoLaw* law) {
    stage_.set_servo_law(law);
    has_law_ = law != nullptr;
  }

  ControlCommand update(const control::ControllerInput& input) override;
  void set_servo_observer(control::ServoObserver observer) override {
    stage_.set_servo_observer(std::move(observer));
  }
  GraspPhase phase() const override { return stage_.phase(); }
  double grasp_time_s() const override { return stage_.grasp_time_s(); }

  /// Per-episode figures for results.jsonl: final_image_err_px (eq. 14 when the descent began),
  /// median_tracking_err_px (median eq. 14 over the servoing frames after the first convergence),
  /// mean_servo_err_px (mean eq. 14 of the servo's predicted corners over every servoing frame, hand-over
  /// transients included: for firl the mean e of its learning steps), the variant, the frames per manoeuvre
  /// (key frames_per_stage).
  nlohmann::ordered_json metrics() const override;

 private:
  control::GraspStage stage_;
  std::string variant_;
  std::vector<double> tracking_err_px_;
  std::map<std::string, int> frames_per_manoeuvre_;
  bool has_law_ = false;
  int servo_frames_ = 0;           // frames begun in track / visual descent
  int law_frames_ = 0;             // of those, frames whose command came from the servo law (the net)
  double servo_err_sum_px_ = 0.0;  // eq. (14) of the servo's features over the servoing frames
  int servo_err_frames_ = 0;
};

}  // namespace vsgrasp::runs
