// The classical image-Jacobian servo, the baseline the paper argues against (ViSP's EYEINHAND_L_cVe_eJe;
// docs/design.md §9):
//   qdot = -(L cVe eJe(q))+ (lambda e + f),   e = s - s*   (px, 8 rows for 4 corners)
// L: stacked point interaction matrices in pixels at the current features with one depth estimate Z;
// (.)+: damped SVD pseudo-inverse (command_math.h); the result is saturated as a whole vector at the joint
// speed limits (Table 1, times speed_fraction). Variants:
//   kPlain             s = the measured corners, f = 0.
//   kKalmanPrediction  s = eq. (6)'s one-frame-ahead prediction of the corners (the paper's use of the Kalman
//                      filter: the predicted features enter the error, eq. 14), f = 0.
//   kFeedForward       s = the filtered current corners, f = -(estimated target feature velocity), i.e.
//                      qdot = -J+ (lambda e + s_dot_target): with s_dot = J qdot + s_dot_target this gives
//                      e_dot = -lambda e, removing the v/lambda lag of the proportional law.
// The Kalman variants run a perception::CornerPredictor with the camera's own image motion as known input
// (ego shift = J_img(q(k-1)) (q(k) - q(k-1)) from the joint readings), so its velocity states are the
// target's image velocity, and eq. (6) predicts the corners for a camera that stops
// (kalman_ego_compensation = false: raw image coordinates, as in the paper).
// Corners are matched to s* by image position (clockwise_order) whenever all four are available; the match
// is kept while some are missing.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <memory>

#include "common/enum_names.h"
#include "control/arm_kinematics.h"
#include "control/controller_input.h"
#include "control/face_back_projection.h"
#include "control/image_features.h"
#include "control/pregrasp.h"
#include "perception/kalman_predictor.h"

namespace vsgrasp::control {

enum class IbvsVariant { kPlain, kKalmanPrediction, kFeedForward };

/// Depth Z used in the interaction matrix and the ego-motion compensation.
enum class DepthMode {
  kReference,        // Z*_i of each corner at the pre-grasp (constant)
  kApparentSize,     // one Z for all corners from the face's apparent edge length (exact only for a face
                     // parallel to the image; biased for the tilted camera of assets/rvm2); Z* if < 4 corners
  kHorizontalPlane,  // per-corner Z_i from back-projecting the corners onto a horizontal plane whose height
                     // follows from the known perimeter (face_back_projection.h; camera orientation from FK
                     // of the measured joints). With < 4 corners: the last plane height, re-intersected from
                     // the current camera pose; Z*_i before the first full view. Default.
};

enum class ControlStatus {
  kOk,
  kTargetLost,  // fewer than min_corners usable corners: the command is zero
};

/// The names a scenario (controller.variant, controller.depth_mode) and the logs use.
inline constexpr EnumNames<IbvsVariant, 3> kIbvsVariantNames{"IBVS variant",
                                                             {{{IbvsVariant::kPlain, "plain"},
                                                               {IbvsVariant::kKalmanPrediction, "kalman"},
                                                               {IbvsVariant::kFeedForward, "feedforward"}}}};
inline constexpr EnumNames<DepthMode, 3> kDepthModeNames{"depth mode",
                                                         {{{DepthMode::kHorizontalPlane, "plane"},
                                                           {DepthMode::kApparentSize, "apparent_size"},
                                                           {DepthMode::kReference, "reference"}}}};
inline constexpr EnumNames<ControlStatus, 2> kControlStatusNames{
    "control status", {{{ControlStatus::kOk, "ok"}, {ControlStatus::kTargetLost, "target_lost"}}}};

std::string to_string(IbvsVariant v);
std::string to_string(ControlStatus s);

struct IbvsConfig {
  IbvsVariant variant = IbvsVariant::kPlain;
  double gain_per_s = 5.0;  // lambda, 1/s (stable below ~50 at Ts = 0.02 with one frame delay)
  DepthMode depth_mode = DepthMode::kHorizontalPlane;
  // damping starts when the image Jacobian's smallest singular value (px/rad) falls below
  // sigma_threshold_px; mu reaches max_damping_px at a singularity. At the pre-grasp of assets/rvm2 with a
  // 640x480, 60 deg camera the singular values are ~2200, 1600, 140, 120 and 4.9 px/rad (the last: v_x vs
  // w_y), so the default leaves the regular workspace undamped.
  double sigma_threshold_px = 2.0;
  double max_damping_px = 5.0;
  double speed_fraction = 1.0;      // saturate at this fraction of the Table 1 speeds, (0, 1]
  int min_corners = 3;              // fewer usable corners -> kTargetLost
  perception::KalmanConfig kalman;  // Kalman variants; kalman.ts_s is the frame period
  // Kalman variants: feed the camera's own image motion to the filter as a known input (default). false =
  // the paper-literal filter on raw image coordinates (kKalmanPrediction only: kFeedForward on raw
  // coordinates, with J_img qdot subtracted from the filter's velocity outside the filter, was unstable in
  // the kinematic loop - the filter's velocity lags the camera's own motion - so the constructor refuses it).
  bool kalman_ego_compensation = true;
};

struct IbvsOutput {
  ControlStatus status = ControlStatus::kTargetLost;
  Vector5d qdot_radps = Vector5d::Zero();              // the command (saturated)
  Vector5d qdot_unsaturated_radps = Vector5d::Zero();  // before saturation
  double saturation_scale = 1.0;                       // 1 = not saturated
  double err_px = 0.0;                                 // eq. (14) between the features used (s) and s*
  double measured_err_px = 0.0;                        // eq. (14) between the measured visible corners and s*
  Corners2d features_px{};                             // s, detector order
  Corners2d reference_px{};                            // s* matched to the detector's indices
  // the Kalman estimate of each corner's own image velocity (0 plain), and ds*/dt matched to the
  // detector's indices (set with status kOk); zero, not Eigen's uninitialised default, until set
  Corners2d feature_velocity_pxps = zero_corners();
  Corners2d reference_velocity_pxps = zero_corners();
  std::array<int, kNumCorners> reference_order{};  // detector index matched to s* corner k
  bool order_valid = false;                        // reference_px / reference_order are set
  std::array<bool, kNumCorners> used{};
  double depth_m = 0.0;                              // mean of the corners' depths
  std::array<double, kNumCorners> corner_depth_m{};  // Z_i used in L (detector order)
  FaceEstimate face;                                 // kHorizontalPlane with 4 corners (else invalid)
  double sigma_min = 0.0, sigma_max = 0.0, damping = 0.0;
  // what a servo law needs beside the features (control/servo_law.h): the joint readings of this frame,
  // the camera Jacobian cJc(q) (camera twist [v; omega] in the camera frame per joint rate) and the image
  // Jacobian L cJc at the features used, px/rad (zero rows for corners not used)
  Vector5d q_rad = Vector5d::Zero();
  Jacobian6x5 camera_jacobian = Jacobian6x5::Zero();
  Eigen::Matrix<double, 2 * kNumCorners, kNumArmJoints> image_jacobian_px =
      Eigen::Matrix<double, 2 * kNumCorners, kNumArmJoints>::Zero();
};

class IbvsController {
 public:
  /// Throws std::invalid_argument on a bad config or intrinsics (perception::KalmanError on a bad Kalman
  /// config). reference: from reference_features() for the same arm, intrinsics and cube.
  IbvsController(const ArmKinematics& arm, const PinholeIntrinsics& intrinsics, const CubeModel& cube,
                 const ReferenceFeatures& reference, const IbvsConfig& config);

  /// One camera frame. Uses only `input` and the controller's own state. Throws std::invalid_argument on
  /// non-finite joint readings.
  IbvsOutput update(const ControllerInput& input);
  /// Replaces s* (e.g. the grasp stage's descent: reference_features at a decreasing height). The corner
  /// match and the filter are kept.
  /// reference_velocity_pxps: ds*/dt of reference.px (same order), fed forward so that a moving reference
  /// is followed without the proportional lag: qdot = -J+ (lambda e + f - ds*/dt).
  void set_reference(const ReferenceFeatures& reference,
                     const Corners2d& reference_velocity_pxps = zero_corners()) {
    reference_ = reference;
    reference_velocity_ = reference_velocity_pxps;
  }
  /// Forgets the filter, the corner match and the previous joint reading (new episode / target lost).
  void reset();

  const IbvsConfig& config() const { return config_; }
  const ReferenceFeatures& reference() const { return reference_; }
  /// The Kalman predictor (Kalman variants), else nullptr.
  const perception::CornerPredictor* predictor() const { return predictor_.get(); }

  /// Image Jacobian (8x5, px/rad) rows for corners px at depth z_m: J = L_px(px, Z) cVe eJe(q).
  static Eigen::Matrix<double, 2 * kNumCorners, kNumArmJoints> image_jacobian(const ArmKinematics& arm,
                                                                              const PinholeIntrinsics& k,
                                                                              const Corners2d& px, double z_m,
                                                                              const Vector5d& q_rad);
  /// The same with one depth per corner.
  static Eigen::Matrix<double, 2 * kNumCorners, kNumArmJoints> image_jacobian(
      const ArmKinematics& arm, const PinholeIntrinsics& k, const Corners2d& px,
      const std::array<double, kNumCorners>& z_m, const Vector5d& q_rad);
  /// Plane height (base z) of the top face from the last full view; NaN before one.
  double plane_z_m() const { return plane_z_m_; }

 private:
  using ImageJacobian8x5 = Eigen::Matrix<double, 2 * kNumCorners, kNumArmJoints>;
  struct Features;  // one frame's features s, which corners are usable, their own image velocity

  Features select_features(const perception::CornerMeasurement& m, const Vector5d& q);
  void match_reference(const Features& f, int n, IbvsOutput& out);
  std::array<double, kNumCorners> corner_depths(const Features& f, int n, const Vector5d& q, IbvsOutput& out);
  ImageJacobian8x5 usable_rows_jacobian(const Features& f, const std::array<double, kNumCorners>& zs,
                                        const Vector5d& q) const;
  void servo_command(const Features& f, int n, const ImageJacobian8x5& j_full, IbvsOutput& out) const;

  ArmKinematics arm_;
  PinholeIntrinsics intrinsics_;
  CubeModel cube_;
  ReferenceFeatures reference_;
  Corners2d reference_velocity_ = zero_corners();  // ds*/dt, reference order
  IbvsConfig config_;
  Vector5d max_speed_;
  std::unique_ptr<perception::CornerPredictor> predictor_;
  // state
  std::array<int, kNumCorners> order_{0, 1, 2, 3};
  bool order_valid_ = false;
  bool has_prev_ = false;
  double plane_z_m_ = std::numeric_limits<double>::quiet_NaN();
  Vector5d q_prev_ = Vector5d::Zero();
  Eigen::Matrix<double, 2 * kNumCorners, kNumArmJoints> j_prev_ =
      Eigen::Matrix<double, 2 * kNumCorners, kNumArmJoints>::Zero();
};

}  // namespace vsgrasp::control
