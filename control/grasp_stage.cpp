#include "control/grasp_stage.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vsgrasp::control {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;
constexpr double kUnseenClimbS = 0.3;  // interception: no full view this long before the last cm: climb

void require(bool ok, const std::string& field, double value, const std::string& allowed) {
  if (!ok)
    throw std::invalid_argument("GraspStageConfig::" + field + " = " + std::to_string(value) + ": must be " +
                                allowed);
}

bool all_visible(const perception::CornerMeasurement& m) {
  for (int i = 0; i < kNumCorners; ++i)
    if (!(m.visible[i] && m.px[i].allFinite())) return false;
  return true;
}

GraspFailure failure_of(IkStatus s) {
  return s == IkStatus::kJointLimit ? GraspFailure::kJointLimit : GraspFailure::kUnreachable;
}

FaceTrackConfig track_config(const GraspStageConfig& c) {
  FaceTrackConfig t;
  t.velocity_window_s = c.velocity_window_s;
  t.fast_speed_mps = c.intercept_min_speed_mps;
  t.reach_band = c.reach_band;
  t.reverses_at_reach_edge = c.reverses_at_reach_edge;
  t.split_at_turns = c.intercept && c.reverses_at_reach_edge;
  return t;
}

SearchSweepConfig sweep_config(const GraspStageConfig& c) {
  SearchSweepConfig s;
  s.radius_m = c.search_radius_m;
  s.height_m = c.search_height_m;
  s.centre_deg = c.search_centre_deg;
  s.sweep_deg = c.search_sweep_deg;
  s.sweep_degps = c.search_sweep_degps;
  s.face_z_m = c.search_face_z_m;
  s.min_radius_m = c.search_min_radius_m;
  s.max_radius_m = c.search_max_radius_m;
  s.blob_hold_s = c.search_blob_hold_s;
  s.approach_height_m = c.approach_height_m;
  return s;
}

}  // namespace

std::string to_string(GraspManoeuvre s) { return to_name(kGraspManoeuvreNames, s); }

std::string to_string(GraspFailure f) { return to_name(kGraspFailureNames, f); }

void validate(const GraspStageConfig& c) {
  require(c.approach_height_m > 0, "approach_height_m", c.approach_height_m, "> 0");
  require(c.descend_speed_mps > 0, "descend_speed_mps", c.descend_speed_mps, "> 0");
  require(c.lift_m > 0, "lift_m", c.lift_m, "> 0");
  require(c.lift_speed_mps > 0, "lift_speed_mps", c.lift_speed_mps, "> 0");
  require(c.hold_s >= 0, "hold_s", c.hold_s, ">= 0");
  require(c.close_time_s > 0, "close_time_s", c.close_time_s, "> 0");
  require(c.align_err_px > 0, "align_err_px", c.align_err_px, "> 0");
  require(c.align_frames >= 1, "align_frames", c.align_frames, ">= 1");
  require(c.coarse_to_track_px > 0, "coarse_to_track_px", c.coarse_to_track_px, "> 0");
  require(c.visual_min_height_m > 0 && c.visual_min_height_m < c.approach_height_m, "visual_min_height_m",
          c.visual_min_height_m, "in (0, approach_height_m)");
  require(c.target_lost_s > 0, "target_lost_s", c.target_lost_s, "> 0");
  require(c.search_timeout_s > 0, "search_timeout_s", c.search_timeout_s, "> 0");
  require(c.unreachable_s >= 0, "unreachable_s", c.unreachable_s, ">= 0");
  require(c.velocity_window_s > 0, "velocity_window_s", c.velocity_window_s, "> 0");
  require(c.lead_s >= 0, "lead_s", c.lead_s, ">= 0");
  require(c.intercept_min_speed_mps >= 0, "intercept_min_speed_mps", c.intercept_min_speed_mps, ">= 0");
  require(c.intercept_descend_speed_mps > 0, "intercept_descend_speed_mps", c.intercept_descend_speed_mps,
          "> 0");
  require(c.intercept_max_sigma_m > 0, "intercept_max_sigma_m", c.intercept_max_sigma_m, "> 0");
  require(c.search_sweep_degps > 0, "search_sweep_degps", c.search_sweep_degps, "> 0");
  require(c.search_min_radius_m > 0 && c.search_min_radius_m < c.search_max_radius_m, "search_min_radius_m",
          c.search_min_radius_m, "in (0, search_max_radius_m)");
  require(c.search_blob_hold_s >= 0, "search_blob_hold_s", c.search_blob_hold_s, ">= 0");
  require(c.joint_limit_margin_deg >= 0 && c.joint_limit_margin_deg < 10, "joint_limit_margin_deg",
          c.joint_limit_margin_deg, "in [0, 10)");
  require(c.settle_tolerance_m > 0, "settle_tolerance_m", c.settle_tolerance_m, "> 0");
  require(c.blind_xy_tolerance_m > 0, "blind_xy_tolerance_m", c.blind_xy_tolerance_m, "> 0");
  require(c.blind_settle_frames >= 1, "blind_settle_frames", c.blind_settle_frames, ">= 1");
  require(c.blind_max_s > 0, "blind_max_s", c.blind_max_s, "> 0");
  require(c.lift_settle_frames >= 1, "lift_settle_frames", c.lift_settle_frames, ">= 1");
}

GraspPhase GraspStage::phase_of(GraspManoeuvre s) {
  switch (s) {
    case GraspManoeuvre::kSearch:
    case GraspManoeuvre::kCoarse:
    case GraspManoeuvre::kTrack:
      return GraspPhase::kApproach;
    case GraspManoeuvre::kDescendVisual:
    case GraspManoeuvre::kDescendBlind:
    case GraspManoeuvre::kIntercept:
      return GraspPhase::kDescend;
    case GraspManoeuvre::kClose:
      return GraspPhase::kClose;
    case GraspManoeuvre::kLift:
      return GraspPhase::kLift;
    case GraspManoeuvre::kHold:
      return GraspPhase::kHold;
    case GraspManoeuvre::kDone:
      return GraspPhase::kDone;
  }
  return GraspPhase::kApproach;
}

GraspStage::GraspStage(const ArmKinematics& arm, const PinholeIntrinsics& intrinsics, const CubeModel& cube,
                       const GraspStageConfig& config, const IbvsConfig& ibvs)
    : arm_(arm),
      ik_(arm_),
      k_(intrinsics),
      cube_(cube),
      cfg_((validate(config), config)),
      ref_approach_(reference_features(arm_, k_, cube_, cfg_.approach_height_m)),
      ibvs_(arm_, k_, cube_, ref_approach_, ibvs),
      track_(track_config(cfg_)),
      planner_({cfg_.intercept, cfg_.intercept_descend_speed_mps}, arm_.max_speed_radps()),
      sweep_(arm_, k_, sweep_config(cfg_)) {
  reference_features(arm_, k_, cube_, cfg_.visual_min_height_m);  // throws if s* leaves the image there
}

void GraspStage::enter(GraspManoeuvre s, double t) {
  manoeuvre_ = s;
  manoeuvre_start_s_ = t;
  settled_frames_ = 0;
  aligned_frames_ = 0;
}

IkResult GraspStage::ik(const Eigen::Vector3d& tcp, const Vector5d& q, double jaw_yaw_rad) const {
  const bool square = std::abs(cube_.size_m.x() - cube_.size_m.y()) < 1e-9;
  return ik_.solve(tcp, jaw_yaw_rad, q(4), square ? kPi / 2 : kPi);
}

// the face from this frame's measured corners, not the servo's filtered ones: the image-plane filter lags
// while the camera itself moves fast (its ego-motion model is first order), by up to 1 cm in the base
// frame; the face track's line fit smooths where the tray's motion is a straight line
void GraspStage::observe(const ControllerInput& in, bool full_view) {
  if (!full_view || manoeuvre_ >= GraspManoeuvre::kClose) return;
  Corners2d px;
  for (int i = 0; i < kNumCorners; ++i) px[i] = in.corners.px[i];
  const FaceEstimate face = estimate_horizontal_face(arm_.base_T_camera(in.joints.q_rad), k_, px, cube_);
  if (track_.observe(in.joints.time_s, face)) jaw_yaw_rad_ = track_.edge_yaw_rad();
}

Meeting GraspStage::plan_meeting(const CameraTick& tick) const {
  return planner_.plan_meeting(track_, tick.t, tick.q, tick.tcp, tick.grasp_z,
                               [&](const Eigen::Vector3d& tcp) { return ik(tcp, tick.q); });
}

Eigen::Vector2d GraspStage::intercept_aim(const CameraTick& tick, const Eigen::Vector3d& now) {
  return planner_.aim(track_, tick.t, frame_period_s(), tick.tcp.head<2>(), now);
}

ServoCommand GraspStage::servo_command(const GraspStageOutput& out, double t) {
  ServoCommand c;
  if (servo_law_) {
    c = servo_law_->command(out.ibvs, t);
  } else {
    c.qdot_radps = out.ibvs.qdot_radps;
  }
  if (servo_observer_) servo_observer_(out.ibvs, t, c);
  return c;
}

bool GraspStage::fail(CameraTick& tick, GraspFailure failure, const std::string& why) {
  tick.out.failure = failure;
  tick.out.failure_reason = why;
  tick.out.value = tick.q;
  tick.out.phase = phase();
  tick.out.manoeuvre = manoeuvre_;
  return true;
}

// position target: top-down IK, on failure hold the current joints (the timers in check_failures decide)
IkResult GraspStage::position(CameraTick& tick, const Eigen::Vector3d& target) {
  const IkResult r = ik(target, tick.q);
  apply_position(tick, r);
  return r;
}

void GraspStage::apply_position(CameraTick& tick, const IkResult& r) {
  tick.out.velocity_mode = false;
  tick.out.value = r.ok() ? r.q_rad : tick.q;
}

// failures before the descent: no face found or face lost too long, pre-grasp without an IK solution, a joint
// at its range while servoing
bool GraspStage::check_failures(CameraTick& tick) {
  if (manoeuvre_ == GraspManoeuvre::kSearch && tick.t - start_s_ > cfg_.search_timeout_s)
    return fail(tick, GraspFailure::kTargetLost,
                "no cube face found within " + std::to_string(cfg_.search_timeout_s) + " s of search");
  if ((manoeuvre_ == GraspManoeuvre::kCoarse || manoeuvre_ == GraspManoeuvre::kTrack ||
       manoeuvre_ == GraspManoeuvre::kDescendVisual) &&
      tick.t - track_.last_view_s() > cfg_.target_lost_s)
    return fail(tick, GraspFailure::kTargetLost,
                "cube face not seen for " + std::to_string(tick.t - track_.last_view_s()) + " s in " +
                    to_string(manoeuvre_));
  if (track_.seen() && manoeuvre_ <= GraspManoeuvre::kDescendVisual) {
    const Eigen::Vector3d c = track_.predicted_centre(tick.t);
    const IkResult pre = ik(Eigen::Vector3d(c.x(), c.y(), track_.top_z_m() + cfg_.approach_height_m), tick.q);
    const IkResult low = ik(Eigen::Vector3d(c.x(), c.y(), tick.grasp_z), tick.q);
    const IkResult& bad = pre.ok() ? low : pre;
    if (bad.ok()) {
      ik_bad_since_s_ = kNaN;
    } else {
      if (std::isnan(ik_bad_since_s_)) ik_bad_since_s_ = tick.t;
      if (tick.t - ik_bad_since_s_ > cfg_.unreachable_s)
        return fail(tick, failure_of(bad.status),
                    "estimated cube position has no top-down grasp: " + bad.message);
    }
  }
  if (manoeuvre_ == GraspManoeuvre::kTrack || manoeuvre_ == GraspManoeuvre::kDescendVisual) {
    const Vector5d lo = arm_.lower_rad(), hi = arm_.upper_rad();
    const double tol = cfg_.joint_limit_margin_deg * kPi / 180.0;
    for (int j = 0; j < kNumArmJoints; ++j)
      if (tick.q(j) < lo(j) + tol || tick.q(j) > hi(j) - tol)
        return fail(tick, GraspFailure::kJointLimit,
                    "joint " + std::to_string(j + 1) + " at its range limit while servoing");
  }
  return false;
}

// back to the coarse approach: position targets to the pre-grasp over the estimated cube
void GraspStage::reapproach(CameraTick& tick) {
  enter(GraspManoeuvre::kCoarse, tick.t);
  position(tick, Eigen::Vector3d(tick.ahead.x(), tick.ahead.y(), track_.top_z_m() + cfg_.approach_height_m));
}

void GraspStage::apply_servo(CameraTick& tick, const ServoCommand& c) {
  tick.out.velocity_mode = true;
  tick.out.value = c.qdot_radps;
  tick.out.servoing = true;
  tick.out.from_servo_law = servo_law_ != nullptr;
}

bool GraspStage::search_frame(CameraTick& tick) {
  if (track_.seen() && tick.full_view) {  // a full view this frame: hand over to the coarse approach at once
    if (cfg_.servo_from_first_view && tick.out.ibvs.status == ControlStatus::kOk &&
        tick.out.measured_err_px < cfg_.coarse_to_track_px) {  // or to the servo, from this very frame
      enter(GraspManoeuvre::kTrack, tick.t);
      tick.out.servo_frame = true;  // the servo acts on this frame
      return track_frame(tick);
    }
    reapproach(tick);
    return false;
  }
  const auto face_z = track_.seen() ? std::optional<double>(track_.top_z_m()) : std::nullopt;
  const SearchSweep::Target s = sweep_.frame(
      tick.t, tick.q, tick.in.corners.blob, face_z, jaw_yaw_rad_,
      [&](const Eigen::Vector3d& tcp, double jaw_yaw_rad) { return ik(tcp, tick.q, jaw_yaw_rad); });
  jaw_yaw_rad_ = s.jaw_yaw_rad;
  apply_position(tick, s.ik);
  if (!s.ik.ok()) return fail(tick, failure_of(s.ik.status), "search pose: " + s.ik.message);
  return false;
}

bool GraspStage::coarse_frame(CameraTick& tick) {
  if (planner_.wants_interception(track_, tick.full_view)) {
    const Meeting m = plan_meeting(tick);
    if (m.found && m.sigma_m <= cfg_.intercept_max_sigma_m) {
      z_cmd_m_ = track_.top_z_m() + cfg_.approach_height_m;
      planner_.reset_aim();
      enter(GraspManoeuvre::kIntercept, tick.t);
      return intercept_frame(tick, m);
    }
  }
  // position-based approach to the pre-grasp above the estimated (predicted) cube position
  position(tick, Eigen::Vector3d(tick.ahead.x(), tick.ahead.y(), track_.top_z_m() + cfg_.approach_height_m));
  if (tick.out.ibvs.status == ControlStatus::kOk && tick.full_view &&
      tick.out.measured_err_px < cfg_.coarse_to_track_px)
    enter(GraspManoeuvre::kTrack, tick.t);
  return false;
}

bool GraspStage::track_frame(CameraTick& tick) {
  if (tick.out.ibvs.status != ControlStatus::kOk ||
      planner_.wants_interception(track_, tick.full_view)) {  // to coarse, which may intercept
    reapproach(tick);
    return false;
  }
  const ServoCommand c = servo_command(tick.out, tick.t);
  if (c.kind == ServoCommand::Kind::kDiverged) return fail(tick, GraspFailure::kLearnerDiverged, c.reason);
  if (c.kind == ServoCommand::Kind::kFallback) {
    reapproach(tick);
    return false;
  }
  apply_servo(tick, c);
  const bool small = tick.full_view && tick.out.measured_err_px < cfg_.align_err_px;
  if (small) converged_once_ = true;
  tick.out.tracking_sample = converged_once_ && tick.full_view;
  aligned_frames_ = small ? aligned_frames_ + 1 : 0;
  if (aligned_frames_ >= cfg_.align_frames) {
    final_track_err_px_ = tick.out.measured_err_px;
    h_ref_m_ = cfg_.approach_height_m;
    enter(GraspManoeuvre::kDescendVisual, tick.t);
  }
  return false;
}

bool GraspStage::descend_visual_frame(CameraTick& tick) {
  if (tick.out.ibvs.status != ControlStatus::kOk) {  // face lost: finish the descent on the estimate
    z_cmd_m_ = tick.tcp.z();
    enter(GraspManoeuvre::kDescendBlind, tick.t);
    position(tick, Eigen::Vector3d(tick.ahead.x(), tick.ahead.y(), z_cmd_m_));
    return false;
  }
  const ServoCommand c = servo_command(tick.out, tick.t);
  if (c.kind == ServoCommand::Kind::kDiverged) return fail(tick, GraspFailure::kLearnerDiverged, c.reason);
  if (c.kind == ServoCommand::Kind::kFallback) {  // back to the pre-grasp height, then track again
    ibvs_.set_reference(ref_approach_);
    reapproach(tick);
    return false;
  }
  apply_servo(tick, c);
  tick.out.tracking_sample = tick.full_view;
  // next frame's reference: s*(h) at the height the descent will have reached, with its image velocity
  const double dt = frame_period_s();
  const double h_next = std::max(cfg_.visual_min_height_m, h_ref_m_ - cfg_.descend_speed_mps * dt);
  const ReferenceFeatures prev = reference_features(arm_, k_, cube_, h_ref_m_);
  const ReferenceFeatures next = reference_features(arm_, k_, cube_, h_next);
  Corners2d vel;
  for (int i = 0; i < kNumCorners; ++i) vel[i] = (next.px[i] - prev.px[i]) / dt;
  ibvs_.set_reference(next, vel);
  h_ref_m_ = h_next;
  if (h_ref_m_ <= cfg_.visual_min_height_m) {
    ibvs_.set_reference(next);
    z_cmd_m_ = tick.tcp.z();
    enter(GraspManoeuvre::kDescendBlind, tick.t);
  }
  return false;
}

bool GraspStage::descend_blind_frame(CameraTick& tick) {
  const double dt = frame_period_s();
  z_cmd_m_ = std::max(tick.grasp_z, z_cmd_m_ - cfg_.descend_speed_mps * dt);
  const IkResult r = position(tick, Eigen::Vector3d(tick.ahead.x(), tick.ahead.y(), z_cmd_m_));
  if (!r.ok()) return fail(tick, failure_of(r.status), "descent target: " + r.message);
  const bool there =
      z_cmd_m_ == tick.grasp_z && std::abs(tick.tcp.z() - tick.grasp_z) < cfg_.settle_tolerance_m &&
      (tick.tcp.head<2>() - track_.predicted_centre(tick.t).head<2>()).norm() < cfg_.blind_xy_tolerance_m;
  settled_frames_ = there ? settled_frames_ + 1 : 0;
  if (settled_frames_ >= cfg_.blind_settle_frames || tick.t - manoeuvre_start_s_ > cfg_.blind_max_s)
    enter(GraspManoeuvre::kClose, tick.t);
  return false;
}

bool GraspStage::intercept_frame(CameraTick& tick, const Meeting& m) {
  if (!m.found || m.sigma_m > cfg_.intercept_max_sigma_m) {  // no meeting the arm can make: track instead
    aligned_frames_ = 0;
    reapproach(tick);
    return false;
  }
  if (tick.t - track_.last_view_s() >
      cfg_.target_lost_s) {  // the prediction has gone stale: search for the cube again
    enter(GraspManoeuvre::kSearch, tick.t);
    sweep_.restart();
    return search_frame(tick);
  }
  tick.out.meeting_m = m.point_m;
  tick.out.meeting_t_s = m.t_s;
  tick.out.meeting_sigma_m = m.sigma_m;
  // over the cube's predicted position; down while the TCP is over it (a gate that narrows with height),
  // the fingertips kept above the face until the TCP is within the jaws' clearance of the centre
  const double dt = frame_period_s();
  const Eigen::Vector3d now = track_.predicted_centre(tick.t);
  const double height = std::max(0.0, tick.tcp.z() - tick.grasp_z);
  const double xy_err = (tick.tcp.head<2>() - now.head<2>()).norm();
  const double above_face_z = track_.top_z_m() + cfg_.tcp_above_tips_m + 0.01;
  // the last centimetre (the fingertips pass the face) on a fresh full view only: a prediction that ran
  // on without one (a shuttle's turn, the jaws hiding the face) may be off by more than the jaws' clearance
  const bool fresh = tick.t - track_.last_view_s() <= 0.1;
  const bool committed = z_cmd_m_ < above_face_z - 1e-9;
  const double floor_z = (xy_err < cfg_.blind_xy_tolerance_m && (fresh || committed))
                             ? tick.grasp_z
                             : std::max(tick.grasp_z, above_face_z);
  const double approach_z = track_.top_z_m() + cfg_.approach_height_m;
  if (!committed &&
      tick.t - track_.last_view_s() > kUnseenClimbS)  // no face for a while: climb to see more of the scene
    z_cmd_m_ = std::min(approach_z, z_cmd_m_ + cfg_.intercept_descend_speed_mps * dt);
  else if (xy_err < cfg_.blind_xy_tolerance_m + 0.25 * height)
    z_cmd_m_ = std::max(floor_z, z_cmd_m_ - cfg_.intercept_descend_speed_mps * dt);
  else if (z_cmd_m_ < floor_z)
    z_cmd_m_ = std::min(floor_z, z_cmd_m_ + cfg_.intercept_descend_speed_mps * dt);  // back over the face
  const Eigen::Vector2d aim = intercept_aim(tick, now);
  const IkResult r = position(tick, Eigen::Vector3d(aim.x(), aim.y(), z_cmd_m_));
  if (!r.ok()) {  // the aim left the reach: the coarse approach (and its unreachable timer) decides
    reapproach(tick);
    return false;
  }
  const bool there = z_cmd_m_ == tick.grasp_z &&
                     std::abs(tick.tcp.z() - tick.grasp_z) < cfg_.settle_tolerance_m &&
                     (tick.tcp.head<2>() - now.head<2>()).norm() < cfg_.blind_xy_tolerance_m;
  settled_frames_ = there ? settled_frames_ + 1 : 0;
  if (settled_frames_ >= cfg_.blind_settle_frames) {
    enter(GraspManoeuvre::kClose, tick.t);
    closing_on_intercept_ = true;
  }
  return false;
}

bool GraspStage::close_frame(CameraTick& tick) {
  tick.out.close_gripper = true;
  // after an interception the jaws keep to the intercepting aim while they close (the cube's motion is fast
  // against their closing time); after the visual descent, to the estimated cube lead_s ahead
  const Eigen::Vector2d xy =
      closing_on_intercept_ ? intercept_aim(tick, track_.predicted_centre(tick.t)) : tick.ahead.head<2>();
  position(tick, Eigen::Vector3d(xy.x(), xy.y(), z_cmd_m_));
  if (tick.t - manoeuvre_start_s_ >= cfg_.close_time_s) {
    grasp_time_s_ = tick.t;
    hold_xy_m_ = tick.tcp.head<2>();
    lift_from_z_m_ = tick.tcp.z();
    z_cmd_m_ = tick.tcp.z();
    enter(GraspManoeuvre::kLift, tick.t);
  }
  return false;
}

bool GraspStage::lift_frame(CameraTick& tick) {
  tick.out.close_gripper = true;
  const double dt = frame_period_s();
  z_cmd_m_ = std::min(lift_from_z_m_ + cfg_.lift_m, z_cmd_m_ + cfg_.lift_speed_mps * dt);
  const IkResult r = position(tick, Eigen::Vector3d(hold_xy_m_.x(), hold_xy_m_.y(), z_cmd_m_));
  if (!r.ok()) return fail(tick, failure_of(r.status), "lift target: " + r.message);
  const bool up = std::abs(tick.tcp.z() - (lift_from_z_m_ + cfg_.lift_m)) < cfg_.settle_tolerance_m;
  settled_frames_ = up ? settled_frames_ + 1 : 0;
  if (settled_frames_ >= cfg_.lift_settle_frames) enter(GraspManoeuvre::kHold, tick.t);
  return false;
}

bool GraspStage::hold_frame(CameraTick& tick) {
  tick.out.close_gripper = true;
  position(tick, Eigen::Vector3d(hold_xy_m_.x(), hold_xy_m_.y(), lift_from_z_m_ + cfg_.lift_m));
  if (manoeuvre_ == GraspManoeuvre::kHold && tick.t - manoeuvre_start_s_ >= cfg_.hold_s)
    enter(GraspManoeuvre::kDone, tick.t);
  return false;
}

GraspStageOutput GraspStage::update(const ControllerInput& in) {
  const double t = in.joints.time_s;
  const Vector5d& q = in.joints.q_rad;
  if (std::isnan(start_s_)) {
    start_s_ = t;
    manoeuvre_start_s_ = t;
  }
  GraspStageOutput out;
  // the servo runs every frame: it keeps the Kalman filter, the corner match and the plane estimate current
  out.ibvs = ibvs_.update(in);
  out.measured_err_px = out.ibvs.measured_err_px;
  const bool full_view = all_visible(in.corners);
  observe(in, full_view);
  const Eigen::Vector3d tcp = arm_.base_T_tcp(q).translation();
  const double grasp_z =
      track_.top_z_m() - cube_.size_m.z() + cfg_.tip_clearance_m + cfg_.tcp_above_tips_m;  // TCP at the grasp

  CameraTick tick{in, t, q, tcp, grasp_z, track_.predicted_centre(t + cfg_.lead_s), full_view, out};
  if (check_failures(tick)) return out;
  out.servo_frame = manoeuvre_ == GraspManoeuvre::kTrack || manoeuvre_ == GraspManoeuvre::kDescendVisual;
  if (run_manoeuvre(tick)) return out;
  if (servo_law_ && !out.from_servo_law) servo_law_->pause(t);
  out.phase = phase();
  out.manoeuvre = manoeuvre_;
  return out;
}

bool GraspStage::run_manoeuvre(CameraTick& tick) {
  switch (manoeuvre_) {
    case GraspManoeuvre::kSearch:
      return search_frame(tick);
    case GraspManoeuvre::kCoarse:
      return coarse_frame(tick);
    case GraspManoeuvre::kTrack:
      return track_frame(tick);
    case GraspManoeuvre::kDescendVisual:
      return descend_visual_frame(tick);
    case GraspManoeuvre::kDescendBlind:
      return descend_blind_frame(tick);
    case GraspManoeuvre::kIntercept:
      return intercept_frame(tick, plan_meeting(tick));
    case GraspManoeuvre::kClose:
      return close_frame(tick);
    case GraspManoeuvre::kLift:
      return lift_frame(tick);
    case GraspManoeuvre::kHold:
    case GraspManoeuvre::kDone:
      return hold_frame(tick);
  }
  return false;
}

}  // namespace vsgrasp::control
