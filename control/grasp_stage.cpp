#include "control/grasp_stage.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vsgrasp::control {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;
constexpr int kFastFramesToIntercept = 10;  // the speed estimate above the threshold this many views in a row
constexpr double kUnseenClimbS = 0.3;       // interception: no full view this long before the last cm: climb
// interception's aim: the integral of the TCP's lag (per frame gain), integrated within this distance of the
// cube, bounded to this much
constexpr double kAimIntegralGain = 0.5;
constexpr double kAimIntegrateWithinM = 0.02;
constexpr double kAimOffsetMaxM = 0.01;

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

}  // namespace

std::string to_string(GraspStageStep s) {
  switch (s) {
    case GraspStageStep::kSearch:
      return "search";
    case GraspStageStep::kCoarse:
      return "coarse";
    case GraspStageStep::kTrack:
      return "track";
    case GraspStageStep::kDescendVisual:
      return "descend_visual";
    case GraspStageStep::kDescendBlind:
      return "descend_blind";
    case GraspStageStep::kIntercept:
      return "intercept";
    case GraspStageStep::kClose:
      return "close";
    case GraspStageStep::kLift:
      return "lift";
    case GraspStageStep::kHold:
      return "hold";
    case GraspStageStep::kDone:
      return "done";
  }
  return "?";
}

std::string to_string(GraspFailure f) {
  switch (f) {
    case GraspFailure::kNone:
      return "none";
    case GraspFailure::kTargetLost:
      return "target_lost";
    case GraspFailure::kUnreachable:
      return "unreachable";
    case GraspFailure::kJointLimit:
      return "joint_limit";
    case GraspFailure::kLearnerDiverged:
      return "learner_diverged";
  }
  return "?";
}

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

GraspPhase GraspStage::phase_of(GraspStageStep s) {
  switch (s) {
    case GraspStageStep::kSearch:
    case GraspStageStep::kCoarse:
    case GraspStageStep::kTrack:
      return GraspPhase::kApproach;
    case GraspStageStep::kDescendVisual:
    case GraspStageStep::kDescendBlind:
    case GraspStageStep::kIntercept:
      return GraspPhase::kDescend;
    case GraspStageStep::kClose:
      return GraspPhase::kClose;
    case GraspStageStep::kLift:
      return GraspPhase::kLift;
    case GraspStageStep::kHold:
      return GraspPhase::kHold;
    case GraspStageStep::kDone:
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
      ibvs_(arm_, k_, cube_, ref_approach_, ibvs) {
  reference_features(arm_, k_, cube_, cfg_.visual_min_height_m);  // throws if s* leaves the image there
}

void GraspStage::enter(GraspStageStep s, double t) {
  step_ = s;
  step_start_s_ = t;
  settled_frames_ = 0;
  aligned_frames_ = 0;
}

IkResult GraspStage::ik(const Eigen::Vector3d& tcp, const Vector5d& q) const {
  const bool square = std::abs(cube_.size_m.x() - cube_.size_m.y()) < 1e-9;
  return ik_.solve(tcp, jaw_yaw_rad_, q(4), square ? kPi / 2 : kPi);
}

void GraspStage::observe_face(double t, const FaceEstimate& f) {
  if (!f.valid) return;
  // a fast shuttle that the estimate says has turned at the band's edge since the last view: the track
  // before the turn belongs to the other direction; start a new one, moving back along the line
  if (cfg_.intercept && cfg_.reverses_at_reach_edge && have_face_ &&
      velocity_mps_.head<2>().norm() >= cfg_.intercept_min_speed_mps && turned_since_last_view(t)) {
    faces_.clear();
    velocity_mps_ = -velocity_mps_;
  }
  faces_.push_back({t, f.centre_m});
  while (!faces_.empty() && faces_.front().t < t - cfg_.velocity_window_s - 1e-9) faces_.pop_front();
  // a fast shuttle's reversal inside the window: the older half moves against the newer one; keep the newer
  if (cfg_.intercept && cfg_.reverses_at_reach_edge && faces_.size() >= 6 &&
      velocity_mps_.head<2>().norm() >= cfg_.intercept_min_speed_mps) {
    const std::size_t h = faces_.size() / 2;
    const Eigen::Vector3d older = faces_[h].centre - faces_.front().centre;
    const Eigen::Vector3d newer = faces_.back().centre - faces_[h].centre;
    if (older.head<2>().dot(newer.head<2>()) < 0) faces_.erase(faces_.begin(), faces_.begin() + h);
  }
  // velocity: least-squares line through the centres of the window (needs >= 0.1 s of samples)
  const double span = faces_.back().t - faces_.front().t;
  velocity_fitted_ = faces_.size() >= 3 && span >= 0.1;
  if (velocity_fitted_) {
    double tm = 0;
    Eigen::Vector3d pm = Eigen::Vector3d::Zero();
    for (const auto& s : faces_) {
      tm += s.t;
      pm += s.centre;
    }
    tm /= faces_.size();
    pm /= faces_.size();
    double stt = 0;
    Eigen::Vector3d stp = Eigen::Vector3d::Zero();
    for (const auto& s : faces_) {
      stt += (s.t - tm) * (s.t - tm);
      stp += (s.t - tm) * (s.centre - pm);
    }
    velocity_mps_ = stp / stt;
    velocity_mps_.z() = 0.0;                    // the tray moves in the horizontal plane
    centre_m_ = pm + velocity_mps_ * (t - tm);  // the fitted line at t (less noisy than the last sample)
    // the fit's scatter (xy): 1 sigma of the line at t and of the velocity
    double rss = 0;
    for (const auto& s : faces_) rss += (s.centre - pm - velocity_mps_ * (s.t - tm)).head<2>().squaredNorm();
    const double n = static_cast<double>(faces_.size());
    const double var = rss / std::max(1.0, n - 2.0);
    velocity_sigma_mps_ = std::sqrt(var / stt);
    centre_sigma_m_ = std::sqrt(var * (1.0 / n + (t - tm) * (t - tm) / stt));
  } else {
    centre_m_ = f.centre_m;
  }
  // frames in a row on which the cube is surely faster than interception's threshold (2 sigma)
  const bool fast = velocity_fitted_ && velocity_mps_.head<2>().norm() - 2.0 * velocity_sigma_mps_ >=
                                            cfg_.intercept_min_speed_mps;
  // (kept while the new track after a turn fills)
  if (velocity_fitted_) fast_frames_ = fast ? fast_frames_ + 1 : 0;
  centre_t_s_ = t;
  top_z_m_ = f.top_z_m;
  // jaw yaw: along the face's first edge (the IK folds it by the cube's symmetry toward the current J5)
  const std::array<int, kNumCorners> o = clockwise_order([&] {
    Corners2d xy;
    for (int i = 0; i < kNumCorners; ++i) xy[i] = f.corners_m[i].head<2>();
    return xy;
  }());
  const Eigen::Vector3d edge = f.corners_m[o[1]] - f.corners_m[o[0]];
  jaw_yaw_rad_ = std::atan2(edge.y(), edge.x());
  have_face_ = true;
  last_face_s_ = t;
}

Eigen::Vector3d GraspStage::blob_target(const perception::FaceBlob& blob, const Vector5d& q) const {
  const double face_z = have_face_ ? top_z_m_ : cfg_.search_face_z_m;
  const Eigen::Vector3d p = point_on_plane(arm_.base_T_camera(q), k_, blob.centroid_px, face_z);
  if (!p.allFinite()) return p;
  // the pre-grasp over that point (there the face would sit at s*), its radius clamped to the reach band
  Eigen::Vector2d xy = p.head<2>();
  const double r = xy.norm();
  if (r < 1e-6) return Eigen::Vector3d::Constant(kNaN);
  xy *= std::clamp(r, cfg_.search_min_radius_m, cfg_.search_max_radius_m) / r;
  return Eigen::Vector3d(xy.x(), xy.y(), face_z + cfg_.approach_height_m);
}

ServoCommand GraspStage::servo_command(const GraspStageOutput& out, double t) {
  if (servo_law_) return servo_law_->command(out.ibvs, t);
  ServoCommand c;
  c.qdot_radps = out.ibvs.qdot_radps;
  return c;
}

bool GraspStage::turned_since_last_view(double t) const {
  const Eigen::Vector2d c = centre_m_.head<2>(), v = velocity_mps_.head<2>();
  const double dt = t - centre_t_s_;
  const auto now = shuttle_position(cfg_.reach_band, c, v, dt);
  const auto later = shuttle_position(cfg_.reach_band, c, v, dt + 1e-3);
  return now && later && (*later - *now).dot(v) < 0;
}

Eigen::Vector3d GraspStage::predicted_centre(double t) const {
  Eigen::Vector3d p = centre_m_ + velocity_mps_ * (t - centre_t_s_);
  if (cfg_.reverses_at_reach_edge && t > centre_t_s_) {  // a shuttle table turns back at the band's edge
    if (const auto xy =
            shuttle_position(cfg_.reach_band, centre_m_.head<2>(), velocity_mps_.head<2>(), t - centre_t_s_))
      p.head<2>() = *xy;
  }
  return p;
}

bool GraspStage::fail(Frame& f, GraspFailure failure, const std::string& why) {
  f.out.failure = failure;
  f.out.failure_reason = why;
  f.out.value = f.q;
  f.out.phase = phase();
  f.out.step = step_;
  return true;
}

// position target: top-down IK, on failure hold the current joints (the timers in check_failures decide)
IkResult GraspStage::position(Frame& f, const Eigen::Vector3d& target) {
  const IkResult r = ik(target, f.q);
  f.out.velocity_mode = false;
  f.out.value = r.ok() ? r.q_rad : f.q;
  return r;
}

// failures before the descent: no face found or face lost too long, pre-grasp without an IK solution, a joint
// at its range while servoing
bool GraspStage::check_failures(Frame& f) {
  if (step_ == GraspStageStep::kSearch && f.t - start_s_ > cfg_.search_timeout_s)
    return fail(f, GraspFailure::kTargetLost,
                "no cube face found within " + std::to_string(cfg_.search_timeout_s) + " s of search");
  if ((step_ == GraspStageStep::kCoarse || step_ == GraspStageStep::kTrack ||
       step_ == GraspStageStep::kDescendVisual) &&
      f.t - last_face_s_ > cfg_.target_lost_s)
    return fail(f, GraspFailure::kTargetLost,
                "cube face not seen for " + std::to_string(f.t - last_face_s_) + " s in " + to_string(step_));
  if (have_face_ && step_ <= GraspStageStep::kDescendVisual) {
    const Eigen::Vector3d c = predicted_centre(f.t);
    const IkResult pre = ik(Eigen::Vector3d(c.x(), c.y(), top_z_m_ + cfg_.approach_height_m), f.q);
    const IkResult low = ik(Eigen::Vector3d(c.x(), c.y(), f.grasp_z), f.q);
    const IkResult& bad = pre.ok() ? low : pre;
    if (bad.ok()) {
      ik_bad_since_s_ = kNaN;
    } else {
      if (std::isnan(ik_bad_since_s_)) ik_bad_since_s_ = f.t;
      if (f.t - ik_bad_since_s_ > cfg_.unreachable_s)
        return fail(f, failure_of(bad.status),
                    "estimated cube position has no top-down grasp: " + bad.message);
    }
  }
  if (step_ == GraspStageStep::kTrack || step_ == GraspStageStep::kDescendVisual) {
    const Vector5d lo = arm_.lower_rad(), hi = arm_.upper_rad();
    const double tol = cfg_.joint_limit_margin_deg * kPi / 180.0;
    for (int j = 0; j < kNumArmJoints; ++j)
      if (f.q(j) < lo(j) + tol || f.q(j) > hi(j) - tol)
        return fail(f, GraspFailure::kJointLimit,
                    "joint " + std::to_string(j + 1) + " at its range limit while servoing");
  }
  return false;
}

// back to the coarse approach: position targets to the pre-grasp over the estimated cube
void GraspStage::reapproach(Frame& f) {
  enter(GraspStageStep::kCoarse, f.t);
  position(f, Eigen::Vector3d(f.ahead.x(), f.ahead.y(), top_z_m_ + cfg_.approach_height_m));
}

void GraspStage::apply_servo(Frame& f, const ServoCommand& c) {
  f.out.velocity_mode = true;
  f.out.value = c.qdot_radps;
  f.out.servoing = true;
  f.out.from_servo_law = servo_law_ != nullptr;
}

bool GraspStage::step_search(Frame& f) {
  if (have_face_ && f.full_view) {  // a full view this frame: hand over to the coarse approach at once
    if (cfg_.servo_from_first_view && f.out.ibvs.status == ControlStatus::kOk &&
        f.out.measured_err_px < cfg_.coarse_to_track_px) {  // or to the servo, from this very frame
      enter(GraspStageStep::kTrack, f.t);
      f.out.servo_step = true;  // the servo acts on this frame
      return step_track(f);
    }
    reapproach(f);
    return false;
  }
  const double a = cfg_.search_sweep_deg * kPi / 180.0;
  const double centre = cfg_.search_centre_deg * kPi / 180.0;
  const double w = cfg_.search_sweep_degps * kPi / 180.0 / std::max(a, 1e-6);
  double dt = 0.0;
  if (std::isnan(search_last_s_)) {
    // first frame: the sweep starts toward the side the current view does not cover (the azimuth of
    // the image centre's ray on the expected face plane; + when that ray misses it)
    const Eigen::Vector3d c =
        point_on_plane(arm_.base_T_camera(f.q), k_, Eigen::Vector2d(k_.cx, k_.cy), cfg_.search_face_z_m);
    search_phase_rad_ = c.allFinite() && std::atan2(c.y(), c.x()) > centre ? kPi : 0.0;
  } else {
    dt = f.t - search_last_s_;
  }
  search_last_s_ = f.t;
  // 1. a partial view (blob without four corners): steer over it
  if (f.in.corners.blob.seen) {
    const Eigen::Vector3d target = blob_target(f.in.corners.blob, f.q);
    if (target.allFinite() && ik(target, f.q).ok()) {
      blob_target_m_ = target;
      blob_seen_s_ = f.t;
    }
  }
  const bool steering = !std::isnan(blob_seen_s_) && f.t - blob_seen_s_ <= cfg_.search_blob_hold_s;
  if (steering) {
    const double az = std::atan2(blob_target_m_.y(), blob_target_m_.x());
    jaw_yaw_rad_ = az + kPi / 2;
    const IkResult r = position(f, blob_target_m_);
    if (r.ok()) {
      sweeping_ = false;
      return false;
    }
  }
  // 2. nothing in view: the survey pose, the waist sweeping centre +- A (a sinusoid whose peak rate is the
  // sweep rate); after a blob it starts at the blob's azimuth, moving on toward that side
  if (!sweeping_) {
    const double az_b = std::atan2(blob_target_m_.y(), blob_target_m_.x()) - centre;
    const double s = std::asin(std::clamp(az_b / std::max(a, 1e-6), -1.0, 1.0));
    search_phase_rad_ = az_b >= 0 ? s : kPi - s;
    sweeping_ = true;
  } else {
    search_phase_rad_ += w * dt;
  }
  const double az = centre + a * std::sin(search_phase_rad_);
  jaw_yaw_rad_ = az + kPi / 2;
  // the survey radius, pulled in (1 cm steps, not below the target band) where the arm cannot reach it
  const auto survey = [&](double radius) {
    return Eigen::Vector3d(radius * std::cos(az), radius * std::sin(az), cfg_.search_height_m);
  };
  double radius = cfg_.search_radius_m;
  while (radius - 0.01 >= cfg_.search_min_radius_m && !ik(survey(radius), f.q).ok()) radius -= 0.01;
  const IkResult r = position(f, survey(radius));
  if (!r.ok()) return fail(f, failure_of(r.status), "search pose: " + r.message);
  return false;
}

bool GraspStage::step_coarse(Frame& f) {
  if (wants_interception(f)) {
    const Meeting m = plan_meeting(f);
    if (m.found && m.sigma_m <= cfg_.intercept_max_sigma_m) {
      z_cmd_m_ = top_z_m_ + cfg_.approach_height_m;
      aim_offset_m_.setZero();
      enter(GraspStageStep::kIntercept, f.t);
      return step_intercept(f, m);
    }
  }
  // position-based approach to the pre-grasp above the estimated (predicted) cube position
  position(f, Eigen::Vector3d(f.ahead.x(), f.ahead.y(), top_z_m_ + cfg_.approach_height_m));
  if (f.out.ibvs.status == ControlStatus::kOk && f.full_view &&
      f.out.measured_err_px < cfg_.coarse_to_track_px)
    enter(GraspStageStep::kTrack, f.t);
  return false;
}

bool GraspStage::step_track(Frame& f) {
  if (f.out.ibvs.status != ControlStatus::kOk || wants_interception(f)) {  // to coarse, which may intercept
    reapproach(f);
    return false;
  }
  const ServoCommand c = servo_command(f.out, f.t);
  if (c.kind == ServoCommand::Kind::kDiverged) return fail(f, GraspFailure::kLearnerDiverged, c.reason);
  if (c.kind == ServoCommand::Kind::kFallback) {
    reapproach(f);
    return false;
  }
  apply_servo(f, c);
  const bool small = f.full_view && f.out.measured_err_px < cfg_.align_err_px;
  if (small) converged_once_ = true;
  f.out.tracking_sample = converged_once_ && f.full_view;
  aligned_frames_ = small ? aligned_frames_ + 1 : 0;
  if (aligned_frames_ >= cfg_.align_frames) {
    final_track_err_px_ = f.out.measured_err_px;
    h_ref_m_ = cfg_.approach_height_m;
    enter(GraspStageStep::kDescendVisual, f.t);
  }
  return false;
}

bool GraspStage::step_descend_visual(Frame& f) {
  if (f.out.ibvs.status != ControlStatus::kOk) {  // face lost: finish the descent on the estimate
    z_cmd_m_ = f.tcp.z();
    enter(GraspStageStep::kDescendBlind, f.t);
    position(f, Eigen::Vector3d(f.ahead.x(), f.ahead.y(), z_cmd_m_));
    return false;
  }
  const ServoCommand c = servo_command(f.out, f.t);
  if (c.kind == ServoCommand::Kind::kDiverged) return fail(f, GraspFailure::kLearnerDiverged, c.reason);
  if (c.kind == ServoCommand::Kind::kFallback) {  // back to the pre-grasp height, then track again
    ibvs_.set_reference(ref_approach_);
    reapproach(f);
    return false;
  }
  apply_servo(f, c);
  f.out.tracking_sample = f.full_view;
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
    z_cmd_m_ = f.tcp.z();
    enter(GraspStageStep::kDescendBlind, f.t);
  }
  return false;
}

bool GraspStage::step_descend_blind(Frame& f) {
  const double dt = frame_period_s();
  z_cmd_m_ = std::max(f.grasp_z, z_cmd_m_ - cfg_.descend_speed_mps * dt);
  const IkResult r = position(f, Eigen::Vector3d(f.ahead.x(), f.ahead.y(), z_cmd_m_));
  if (!r.ok()) return fail(f, failure_of(r.status), "descent target: " + r.message);
  const bool there = z_cmd_m_ == f.grasp_z && std::abs(f.tcp.z() - f.grasp_z) < cfg_.settle_tolerance_m &&
                     (f.tcp.head<2>() - predicted_centre(f.t).head<2>()).norm() < cfg_.blind_xy_tolerance_m;
  settled_frames_ = there ? settled_frames_ + 1 : 0;
  if (settled_frames_ >= cfg_.blind_settle_frames || f.t - step_start_s_ > cfg_.blind_max_s)
    enter(GraspStageStep::kClose, f.t);
  return false;
}

bool GraspStage::wants_interception(const Frame& f) const {
  return cfg_.intercept && have_face_ && f.full_view && fast_frames_ >= kFastFramesToIntercept;
}

GraspStage::Meeting GraspStage::plan_meeting(const Frame& f) const {
  constexpr double kStep = 0.02, kHorizon = 3.0;
  const Vector5d speed = arm_.max_speed_radps();
  Meeting m;
  for (double tau = kStep; tau <= kHorizon + 1e-9; tau += kStep) {
    const Eigen::Vector3d c = predicted_centre(f.t + tau);
    const Eigen::Vector3d grasp(c.x(), c.y(), f.grasp_z);
    const IkResult r = ik(grasp, f.q);
    if (!r.ok()) continue;
    // the slowest joint at half its Table 1 speed, and the descent at its own speed
    const double joints_s = ((r.q_rad - f.q).cwiseAbs().array() / (0.5 * speed.array())).maxCoeff();
    const double descent_s = std::max(0.0, f.tcp.z() - f.grasp_z) / cfg_.intercept_descend_speed_mps;
    if (std::max(joints_s, descent_s) <= tau) {
      m.found = true;
      m.t_s = f.t + tau;
      m.point_m = grasp;
      m.sigma_m = centre_sigma_m_ + velocity_sigma_mps_ * tau;
      return m;
    }
  }
  return m;
}

// the joint reference reaches each target at the end of the frame interval: aim at the cube's predicted
// position one frame ahead, plus an integral of the TCP's lag behind it (the joint motors' own lag),
// integrated once the TCP is near and bounded (no wind-up while the arm runs at its speed limits)
Eigen::Vector2d GraspStage::intercept_aim(const Frame& f, const Eigen::Vector3d& now) {
  const double dt = frame_period_s();
  if ((f.tcp.head<2>() - now.head<2>()).norm() < kAimIntegrateWithinM) {
    aim_offset_m_ += kAimIntegralGain * (now.head<2>() - f.tcp.head<2>());
    if (aim_offset_m_.norm() > kAimOffsetMaxM) aim_offset_m_ *= kAimOffsetMaxM / aim_offset_m_.norm();
  }
  return predicted_centre(f.t + dt).head<2>() + aim_offset_m_;
}

bool GraspStage::step_intercept(Frame& f, const Meeting& m) {
  if (!m.found || m.sigma_m > cfg_.intercept_max_sigma_m) {  // no meeting the arm can make: track instead
    aligned_frames_ = 0;
    reapproach(f);
    return false;
  }
  if (f.t - last_face_s_ > cfg_.target_lost_s) {  // the prediction has gone stale: search for the cube again
    enter(GraspStageStep::kSearch, f.t);
    search_last_s_ = kNaN;
    blob_seen_s_ = kNaN;
    sweeping_ = true;
    return step_search(f);
  }
  f.out.meeting_m = m.point_m;
  f.out.meeting_t_s = m.t_s;
  f.out.meeting_sigma_m = m.sigma_m;
  // over the cube's predicted position; down while the TCP is over it (a gate that narrows with height),
  // the fingertips kept above the face until the TCP is within the jaws' clearance of the centre
  const double dt = frame_period_s();
  const Eigen::Vector3d now = predicted_centre(f.t);
  const double height = std::max(0.0, f.tcp.z() - f.grasp_z);
  const double xy_err = (f.tcp.head<2>() - now.head<2>()).norm();
  const double above_face_z = top_z_m_ + cfg_.tcp_above_tips_m + 0.01;
  // the last centimetre (the fingertips pass the face) on a fresh full view only: a prediction that ran
  // on without one (a shuttle's turn, the jaws hiding the face) may be off by more than the jaws' clearance
  const bool fresh = f.t - last_face_s_ <= 0.1;
  const bool committed = z_cmd_m_ < above_face_z - 1e-9;
  const double floor_z = (xy_err < cfg_.blind_xy_tolerance_m && (fresh || committed))
                             ? f.grasp_z
                             : std::max(f.grasp_z, above_face_z);
  const double approach_z = top_z_m_ + cfg_.approach_height_m;
  if (!committed &&
      f.t - last_face_s_ > kUnseenClimbS)  // no face for a while: climb to see more of the scene
    z_cmd_m_ = std::min(approach_z, z_cmd_m_ + cfg_.intercept_descend_speed_mps * dt);
  else if (xy_err < cfg_.blind_xy_tolerance_m + 0.25 * height)
    z_cmd_m_ = std::max(floor_z, z_cmd_m_ - cfg_.intercept_descend_speed_mps * dt);
  else if (z_cmd_m_ < floor_z)
    z_cmd_m_ = std::min(floor_z, z_cmd_m_ + cfg_.intercept_descend_speed_mps * dt);  // back over the face
  const Eigen::Vector2d aim = intercept_aim(f, now);
  const IkResult r = position(f, Eigen::Vector3d(aim.x(), aim.y(), z_cmd_m_));
  if (!r.ok()) {  // the aim left the reach: the coarse approach (and its unreachable timer) decides
    reapproach(f);
    return false;
  }
  const bool there = z_cmd_m_ == f.grasp_z && std::abs(f.tcp.z() - f.grasp_z) < cfg_.settle_tolerance_m &&
                     (f.tcp.head<2>() - now.head<2>()).norm() < cfg_.blind_xy_tolerance_m;
  settled_frames_ = there ? settled_frames_ + 1 : 0;
  if (settled_frames_ >= cfg_.blind_settle_frames) {
    enter(GraspStageStep::kClose, f.t);
    closing_on_intercept_ = true;
  }
  return false;
}

bool GraspStage::step_close(Frame& f) {
  f.out.close_gripper = true;
  // after an interception the jaws keep to the intercepting aim while they close (the cube's motion is fast
  // against their closing time); after the visual descent, to the estimated cube lead_s ahead
  const Eigen::Vector2d xy =
      closing_on_intercept_ ? intercept_aim(f, predicted_centre(f.t)) : f.ahead.head<2>();
  position(f, Eigen::Vector3d(xy.x(), xy.y(), z_cmd_m_));
  if (f.t - step_start_s_ >= cfg_.close_time_s) {
    grasp_time_s_ = f.t;
    hold_xy_m_ = f.tcp.head<2>();
    lift_from_z_m_ = f.tcp.z();
    z_cmd_m_ = f.tcp.z();
    enter(GraspStageStep::kLift, f.t);
  }
  return false;
}

bool GraspStage::step_lift(Frame& f) {
  f.out.close_gripper = true;
  const double dt = frame_period_s();
  z_cmd_m_ = std::min(lift_from_z_m_ + cfg_.lift_m, z_cmd_m_ + cfg_.lift_speed_mps * dt);
  const IkResult r = position(f, Eigen::Vector3d(hold_xy_m_.x(), hold_xy_m_.y(), z_cmd_m_));
  if (!r.ok()) return fail(f, failure_of(r.status), "lift target: " + r.message);
  const bool up = std::abs(f.tcp.z() - (lift_from_z_m_ + cfg_.lift_m)) < cfg_.settle_tolerance_m;
  settled_frames_ = up ? settled_frames_ + 1 : 0;
  if (settled_frames_ >= cfg_.lift_settle_frames) enter(GraspStageStep::kHold, f.t);
  return false;
}

bool GraspStage::step_hold(Frame& f) {
  f.out.close_gripper = true;
  position(f, Eigen::Vector3d(hold_xy_m_.x(), hold_xy_m_.y(), lift_from_z_m_ + cfg_.lift_m));
  if (step_ == GraspStageStep::kHold && f.t - step_start_s_ >= cfg_.hold_s) enter(GraspStageStep::kDone, f.t);
  return false;
}

GraspStageOutput GraspStage::update(const ControllerInput& in) {
  const double t = in.joints.time_s;
  const Vector5d& q = in.joints.q_rad;
  if (std::isnan(start_s_)) {
    start_s_ = t;
    step_start_s_ = t;
  }
  GraspStageOutput out;
  // the servo runs every frame: it keeps the Kalman filter, the corner match and the plane estimate current
  out.ibvs = ibvs_.step(in);
  out.measured_err_px = out.ibvs.measured_err_px;
  const bool full_view = all_visible(in.corners);
  const bool before_close = step_ < GraspStageStep::kClose;
  if (full_view && before_close) {
    // the face from this frame's measured corners, not the servo's filtered ones: the image-plane filter
    // lags while the camera itself moves fast (its ego-motion model is first order), by up to 1 cm in the
    // base frame; the face track's line fit below smooths where the tray's motion is a straight line
    Corners2d px;
    for (int i = 0; i < kNumCorners; ++i) px[i] = in.corners.px[i];
    observe_face(t, estimate_horizontal_face(arm_.base_T_camera(q), k_, px, cube_));
  }
  const Eigen::Vector3d tcp = arm_.base_T_tcp(q).translation();
  const double grasp_z =
      top_z_m_ - cube_.size_m.z() + cfg_.tip_clearance_m + cfg_.tcp_above_tips_m;  // TCP at the grasp

  Frame f{in, t, q, tcp, grasp_z, predicted_centre(t + cfg_.lead_s), full_view, out};
  if (check_failures(f)) return out;
  out.servo_step = step_ == GraspStageStep::kTrack || step_ == GraspStageStep::kDescendVisual;
  bool failed = false;
  switch (step_) {
    case GraspStageStep::kSearch:
      failed = step_search(f);
      break;
    case GraspStageStep::kCoarse:
      failed = step_coarse(f);
      break;
    case GraspStageStep::kTrack:
      failed = step_track(f);
      break;
    case GraspStageStep::kDescendVisual:
      failed = step_descend_visual(f);
      break;
    case GraspStageStep::kDescendBlind:
      failed = step_descend_blind(f);
      break;
    case GraspStageStep::kIntercept:
      failed = step_intercept(f, plan_meeting(f));
      break;
    case GraspStageStep::kClose:
      failed = step_close(f);
      break;
    case GraspStageStep::kLift:
      failed = step_lift(f);
      break;
    case GraspStageStep::kHold:
    case GraspStageStep::kDone:
      failed = step_hold(f);
      break;
  }
  if (failed) return out;
  if (servo_law_ && !out.from_servo_law) servo_law_->pause(t);
  out.phase = phase();
  out.step = step_;
  return out;
}

}  // namespace vsgrasp::control
