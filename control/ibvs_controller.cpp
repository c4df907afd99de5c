#include "control/ibvs_controller.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "control/command_math.h"

namespace vsgrasp::control {

std::string to_string(IbvsVariant v) { return to_name(kIbvsVariantNames, v); }

std::string to_string(ControlStatus s) { return to_name(kControlStatusNames, s); }

IbvsController::IbvsController(const ArmKinematics& arm, const PinholeIntrinsics& intrinsics,
                               const CubeModel& cube, const ReferenceFeatures& reference,
                               const IbvsConfig& config)
    : arm_(arm), intrinsics_(intrinsics), cube_(cube), reference_(reference), config_(config) {
  check_intrinsics(intrinsics_);
  if (!(config_.gain_per_s > 0.0 && std::isfinite(config_.gain_per_s)))
    throw std::invalid_argument("IbvsConfig::gain_per_s must be > 0, got " +
                                std::to_string(config_.gain_per_s));
  if (!(config_.speed_fraction > 0.0 && config_.speed_fraction <= 1.0))
    throw std::invalid_argument("IbvsConfig::speed_fraction must be in (0, 1], got " +
                                std::to_string(config_.speed_fraction));
  if (config_.min_corners < 1 || config_.min_corners > kNumCorners)
    throw std::invalid_argument("IbvsConfig::min_corners must be 1..4, got " +
                                std::to_string(config_.min_corners));
  if (!(reference_.depth_m > 0.0))
    throw std::invalid_argument(
        "IbvsController: reference depth must be > 0; build it with reference_features()");
  if (config_.variant == IbvsVariant::kFeedForward && !config_.kalman_ego_compensation)
    throw std::invalid_argument(
        "IbvsConfig: the feed-forward variant needs kalman_ego_compensation = true (the raw-coordinate "
        "filter's "
        "velocity includes the camera's own motion)");
  max_speed_ = config_.speed_fraction * arm_.max_speed_radps();
  if (config_.variant != IbvsVariant::kPlain)
    predictor_ = std::make_unique<perception::CornerPredictor>(config_.kalman);
}

void IbvsController::reset() {
  if (predictor_) predictor_->reset();
  order_valid_ = false;
  has_prev_ = false;
  plane_z_m_ = std::numeric_limits<double>::quiet_NaN();
  j_prev_.setZero();
}

Eigen::Matrix<double, 2 * kNumCorners, kNumArmJoints> IbvsController::image_jacobian(
    const ArmKinematics& arm, const PinholeIntrinsics& k, const Corners2d& px, double z, const Vector5d& q) {
  // cJc = cVe eJe: the camera twist in the camera frame per joint rate
  const Jacobian6x5 cjc = arm.camera_jacobian_in_camera(q);
  Eigen::Matrix<double, 2 * kNumCorners, kNumArmJoints> j;
  for (int i = 0; i < kNumCorners; ++i) j.middleRows<2>(2 * i) = point_interaction_px(k, px[i], z) * cjc;
  return j;
}

Eigen::Matrix<double, 2 * kNumCorners, kNumArmJoints> IbvsController::image_jacobian(
    const ArmKinematics& arm, const PinholeIntrinsics& k, const Corners2d& px,
    const std::array<double, kNumCorners>& z, const Vector5d& q) {
  const Jacobian6x5 cjc = arm.camera_jacobian_in_camera(q);
  Eigen::Matrix<double, 2 * kNumCorners, kNumArmJoints> j;
  for (int i = 0; i < kNumCorners; ++i) j.middleRows<2>(2 * i) = point_interaction_px(k, px[i], z[i]) * cjc;
  return j;
}

// The features s of one frame (detector order): which corners are usable, where, and (Kalman variants)
// each one's own image velocity.
struct IbvsController::Features {
  Corners2d s{};
  std::array<bool, kNumCorners> use{};
  Corners2d target_vel = zero_corners();  // stays 0 without a Kalman estimate (plain)
  int count() const {
    int n = 0;
    for (bool u : use) n += u ? 1 : 0;
    return n;
  }
};

// kPlain: the measured corners. Kalman variants: the predictor's, updated with the ego shift, the image
// motion the camera's own motion caused since the last frame (first order).
IbvsController::Features IbvsController::select_features(const perception::CornerMeasurement& m,
                                                         const Vector5d& q) {
  Features f;
  if (!predictor_) {
    for (int i = 0; i < kNumCorners; ++i) {
      f.use[i] = m.visible[i] && m.px[i].allFinite();
      f.s[i] = f.use[i] ? m.px[i] : Eigen::Vector2d::Zero();
    }
    return f;
  }
  Eigen::Matrix<double, 2 * kNumCorners, 1> ego = Eigen::Matrix<double, 2 * kNumCorners, 1>::Zero();
  if (has_prev_ && config_.kalman_ego_compensation) ego = j_prev_ * (q - q_prev_);
  const perception::CornerPrediction& p = predictor_->update(m, ego);
  for (int i = 0; i < kNumCorners; ++i) {
    f.use[i] = p.tracked[i];
    if (!f.use[i]) continue;
    f.s[i] =
        config_.variant == IbvsVariant::kKalmanPrediction ? p.predicted_px[i] : p.position_px[i];  // eq. (6)
    f.target_vel[i] = p.velocity_pxps[i];
  }
  return f;
}

// Matches the corners to s* by image position when all four are there; the match is kept while some are
// missing.
void IbvsController::match_reference(const Features& f, int n, IbvsOutput& out) {
  if (n == kNumCorners) {
    order_ = clockwise_order(f.s);
    order_valid_ = true;
  }
  if (order_valid_)
    for (int k = 0; k < kNumCorners; ++k) out.reference_px[order_[k]] = reference_.px[k];
  out.reference_order = order_;
  out.order_valid = order_valid_;
}

// Z_i per corner by config_.depth_mode, the reference depths of the matched corners as the fallback
// (kHorizontalPlane: the face estimate into out.face).
std::array<double, kNumCorners> IbvsController::corner_depths(const Features& f, int n, const Vector5d& q,
                                                              IbvsOutput& out) {
  std::array<double, kNumCorners> zs;
  zs.fill(reference_.depth_m);
  if (order_valid_)
    for (int k = 0; k < kNumCorners; ++k) zs[order_[k]] = reference_.corner_depth_m[k];
  if (config_.depth_mode == DepthMode::kApparentSize && n == kNumCorners) {
    zs.fill(depth_from_apparent_size(intrinsics_, f.s, cube_.size_m.x()));
  } else if (config_.depth_mode == DepthMode::kHorizontalPlane) {
    const Eigen::Isometry3d base_T_camera = arm_.base_T_camera(q);
    if (n == kNumCorners) {
      out.face = estimate_horizontal_face(base_T_camera, intrinsics_, f.s, cube_);
      if (out.face.valid) plane_z_m_ = out.face.top_z_m;
    }
    if (std::isfinite(plane_z_m_)) {
      for (int i = 0; i < kNumCorners; ++i) {
        if (!f.use[i]) continue;
        const double z = depth_on_plane(base_T_camera, intrinsics_, f.s[i], plane_z_m_);
        if (std::isfinite(z) && z > 1e-3) zs[i] = z;
      }
    }
  }
  return zs;
}

// The image Jacobian of all corners with a position, zero rows for the others.
IbvsController::ImageJacobian8x5 IbvsController::usable_rows_jacobian(
    const Features& f, const std::array<double, kNumCorners>& zs, const Vector5d& q) const {
  Corners2d s_full = f.s;
  for (int i = 0; i < kNumCorners; ++i)
    if (!f.use[i]) s_full[i] = Eigen::Vector2d(intrinsics_.cx, intrinsics_.cy);
  ImageJacobian8x5 j_full = image_jacobian(arm_, intrinsics_, s_full, zs, q);
  for (int i = 0; i < kNumCorners; ++i)
    if (!f.use[i]) j_full.middleRows<2>(2 * i).setZero();
  return j_full;
}

// The law qdot = -J+ (lambda e + f - ds*/dt) over the n usable corners' rows, saturated as a whole vector.
void IbvsController::servo_command(const Features& f, int n, const ImageJacobian8x5& j_full,
                                   IbvsOutput& out) const {
  Corners2d ref_vel_matched = zero_corners();
  for (int k = 0; k < kNumCorners; ++k) ref_vel_matched[order_[k]] = reference_velocity_[k];
  out.reference_velocity_pxps = ref_vel_matched;
  // stack the used rows: J (2n x 5), lambda e + f (2n)
  Eigen::MatrixXd j(2 * n, kNumArmJoints);
  Eigen::VectorXd rhs(2 * n);
  for (int i = 0, r = 0; i < kNumCorners; ++i) {
    if (!f.use[i]) continue;
    j.middleRows(r, 2) = j_full.middleRows<2>(2 * i);
    Eigen::Vector2d rhs_i = config_.gain_per_s * (f.s[i] - out.reference_px[i]);
    if (config_.variant == IbvsVariant::kFeedForward) rhs_i += f.target_vel[i];
    rhs_i -= ref_vel_matched[i];
    rhs.segment<2>(r) = rhs_i;
    r += 2;
  }
  const DampedPinv pinv = damped_pinv(j, config_.sigma_threshold_px, config_.max_damping_px);
  out.sigma_min = pinv.sigma_min;
  out.sigma_max = pinv.sigma_max;
  out.damping = pinv.damping;
  out.qdot_unsaturated_radps = -pinv.pinv * rhs;
  out.qdot_radps = out.qdot_unsaturated_radps;
  out.saturation_scale = saturate_whole_vector(&out.qdot_radps, max_speed_);
}

IbvsOutput IbvsController::update(const ControllerInput& in) {
  const Vector5d& q = in.joints.q_rad;
  if (!q.allFinite()) throw std::invalid_argument("IbvsController::update: non-finite joint readings");
  IbvsOutput out;
  const perception::CornerMeasurement& m = in.corners;
  // features s (detector order) and which corners are usable
  const Features f = select_features(m, q);
  const int n = f.count();
  out.used = f.use;
  out.features_px = f.s;
  out.feature_velocity_pxps = f.target_vel;
  // s* matched to the corners, the depth estimate per corner
  match_reference(f, n, out);
  out.corner_depth_m = corner_depths(f, n, q, out);
  const std::array<double, kNumCorners>& zs = out.corner_depth_m;
  out.depth_m = 0.25 * (zs[0] + zs[1] + zs[2] + zs[3]);
  // the image Jacobian, kept for the next ego shift
  const ImageJacobian8x5 j_full = usable_rows_jacobian(f, zs, q);
  out.q_rad = q;
  out.camera_jacobian = arm_.camera_jacobian_in_camera(q);
  out.image_jacobian_px = j_full;
  j_prev_ = j_full;
  q_prev_ = q;
  has_prev_ = true;
  // the error of the measured corners, then the command from the features used
  std::array<bool, kNumCorners> measured{};
  for (int i = 0; i < kNumCorners; ++i) measured[i] = m.visible[i] && m.px[i].allFinite();
  if (order_valid_) out.measured_err_px = mean_corner_error_px(m.px, out.reference_px, measured);  // eq. (14)
  if (n < config_.min_corners || !order_valid_) {
    out.status = ControlStatus::kTargetLost;
    return out;
  }
  out.err_px = mean_corner_error_px(f.s, out.reference_px, f.use);  // eq. (14)
  servo_command(f, n, j_full, out);
  out.status = ControlStatus::kOk;
  return out;
}

}  // namespace vsgrasp::control
