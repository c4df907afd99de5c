#include "runs/controllers/ibvs_episode_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runs/scenario/scenario_error.h"
#include "sim/world_config.h"

namespace vsgrasp::runs {
namespace {

control::GraspStage make_stage(const Scenario& s, const RunOptions& o, const control::ArmKinematics& arm,
                               const render::Intrinsics& k, std::optional<control::IbvsVariant> variant) {
  const double ts = camera_frame_period_s(s.camera);
  control::IbvsConfig ibvs = ibvs_config(s, o, ts);
  if (variant) ibvs.variant = *variant;
  try {
    return control::GraspStage(arm, k, cube_model(s), grasp_stage_config(s), ibvs);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(s.source() + ": the ibvs controller refuses these settings: " + e.what());
  }
}

}  // namespace

control::IbvsConfig ibvs_config(const Scenario& s, const RunOptions& o, double frame_period_s) {
  const ControllerSpec& c = s.controller;
  control::IbvsConfig cfg;
  cfg.variant =
      o.predictor == "none" ? control::IbvsVariant::kPlain : from_name(control::kIbvsVariantNames, c.variant);
  cfg.gain_per_s = c.gain_per_s;
  cfg.depth_mode = from_name(control::kDepthModeNames, c.depth_mode);
  cfg.speed_fraction = c.speed_fraction;
  cfg.kalman.ts_s = frame_period_s;
  cfg.kalman.process_std_pxps2 = c.kalman_process_std_pxps2;
  cfg.kalman.measurement_std_px = c.kalman_measurement_std_px;
  cfg.kalman.max_missed_frames = c.kalman_max_missed_frames;
  return cfg;
}

control::CubeModel cube_model(const Scenario& s) {
  control::CubeModel c;
  c.size_m = Eigen::Vector3d(s.cube.size_m[0], s.cube.size_m[1], s.cube.size_m[2]);
  return c;
}

control::GraspStageConfig grasp_stage_config(const Scenario& s) {
  control::GraspStageConfig g;
  static_cast<control::GraspMotion&>(g) = s.grasp;  // the motion part of grasp.* (not the squeeze)
  static_cast<control::StageThresholds&>(g) = s.controller;
  g.lift_speed_mps = kGraspLiftSpeedMps;
  // the face plane the search assumes before its first full estimate: the set-up's support (table top +
  // tray thickness, the defaults runs/episode/episode_runner.cpp keeps) + the cube height - known set-up, no
  // measurement of this episode
  const sim::WorldConfig world;
  g.search_face_z_m = world.table.top_z_m + world.tray.size_m.z() + s.cube.size_m[2];
  // the workspace prior a real cell has (not this episode's cube): the survey sweeps the start band's
  // azimuths with a 5 degree margin at its outer radius, and partial-view targets stay within the reach
  // band widened by 5 cm inward and 3 cm outward (the shipped bands give the former constants 0.50 m,
  // +-40 degrees, 0.36-0.56 m)
  const WorkspaceSpec& w = s.workspace;
  g.search_radius_m = w.start_radius_m.max;
  g.search_centre_deg = 0.5 * (w.start_azimuth_deg.min + w.start_azimuth_deg.max);
  g.search_sweep_deg = 0.5 * (w.start_azimuth_deg.max - w.start_azimuth_deg.min) + 5.0;
  // a wider sweep runs faster, up to 120 deg/s peak (J1's Table 1 limit is 140), so one sweep takes about
  // as long as the shipped +-40 degrees at 60 deg/s
  g.search_sweep_degps = std::clamp(60.0 * g.search_sweep_deg / 40.0, 60.0, 120.0);
  g.search_min_radius_m = w.reach_radius_m.min - 0.05;
  g.search_max_radius_m = w.reach_radius_m.max + 0.03;
  // the band the cube stays in, and a shuttle table's reversal at its edge (known to the cell)
  g.reach_band = reach_band(w);
  g.reverses_at_reach_edge = w.boundary == "shuttle";
  return g;
}

IbvsEpisodeController::IbvsEpisodeController(const Scenario& scenario, const RunOptions& options,
                                             const control::ArmKinematics& arm,
                                             const render::Intrinsics& intrinsics,
                                             std::optional<control::IbvsVariant> variant)
    : stage_(make_stage(scenario, options, arm, intrinsics, variant)),
      variant_(control::to_string(stage_.ibvs().config().variant)) {}

ControlCommand IbvsEpisodeController::update(const control::ControllerInput& input) {
  const control::GraspStageOutput out = stage_.update(input);
  ++frames_per_manoeuvre_[control::to_string(out.manoeuvre)];
  servo_frames_ += out.servo_frame ? 1 : 0;
  law_frames_ += out.from_servo_law ? 1 : 0;
  if (out.servo_frame && out.ibvs.status == control::ControlStatus::kOk && std::isfinite(out.ibvs.err_px)) {
    servo_err_sum_px_ += out.ibvs.err_px;
    ++servo_err_frames_;
  }
  if (out.tracking_sample && std::isfinite(out.measured_err_px))
    tracking_err_px_.push_back(out.measured_err_px);
  ControlCommand cmd;
  cmd.mode = out.velocity_mode ? ControlCommand::Mode::kVelocity : ControlCommand::Mode::kPosition;
  cmd.value = out.value;
  cmd.close_gripper = out.close_gripper;
  cmd.servoing = out.servoing;
  if (out.failure != control::GraspFailure::kNone) {
    cmd.failure = out.failure == control::GraspFailure::kTargetLost        ? EpisodeOutcome::kTargetLost
                  : out.failure == control::GraspFailure::kJointLimit      ? EpisodeOutcome::kJointLimit
                  : out.failure == control::GraspFailure::kLearnerDiverged ? EpisodeOutcome::kLearnerDiverged
                                                                           : EpisodeOutcome::kUnreachable;
    cmd.failure_reason = out.failure_reason;
  }
  bool any = false;
  for (bool u : out.ibvs.used) any = any || u;
  const bool matched = out.ibvs.status == control::ControlStatus::kOk || any;
  cmd.has_features = matched && out.phase != GraspPhase::kLift && out.phase != GraspPhase::kHold &&
                     out.phase != GraspPhase::kDone;
  for (int i = 0; i < 4; ++i) {
    cmd.predicted_px[i] = out.ibvs.used[i]
                              ? out.ibvs.features_px[i]
                              : Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
    cmd.reference_px[i] = out.ibvs.reference_px[i];
  }
  bool measured = true;
  for (int i = 0; i < 4; ++i) measured = measured && input.corners.visible[i];
  cmd.image_error_px =
      measured && cmd.has_features ? out.measured_err_px : std::numeric_limits<double>::quiet_NaN();
  cmd.meeting_m = out.meeting_m;
  cmd.meeting_t_s = out.meeting_t_s;
  cmd.meeting_sigma_m = out.meeting_sigma_m;
  return cmd;
}

nlohmann::ordered_json IbvsEpisodeController::metrics() const {
  nlohmann::ordered_json j;
  j["variant"] = variant_;
  const double final_err = stage_.final_track_err_px();
  j["final_image_err_px"] =
      std::isfinite(final_err) ? nlohmann::ordered_json(final_err) : nlohmann::ordered_json();
  if (tracking_err_px_.empty()) {
    j["median_tracking_err_px"] = nullptr;
  } else {
    std::vector<double> v = tracking_err_px_;
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    j["median_tracking_err_px"] = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
  j["tracking_frames"] = tracking_err_px_.size();
  j["mean_servo_err_px"] = servo_err_frames_ ? nlohmann::ordered_json(servo_err_sum_px_ / servo_err_frames_)
                                             : nlohmann::ordered_json();
  j["frames_per_stage"] = frames_per_manoeuvre_;
  if (has_law_) {
    j["servo_frames"] = servo_frames_;
    j["net_frames"] = law_frames_;
    j["net_share"] = servo_frames_ ? static_cast<double>(law_frames_) / servo_frames_ : 0.0;
  }
  return j;
}

}  // namespace vsgrasp::runs
