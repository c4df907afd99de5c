// Kalman prediction of the four corners' image coordinates (Jun & Sim, section 2; docs/design.md §7).
//
// WHAT IT TRACKS. Eight independent constant-acceleration filters, one per image coordinate
// (u0 v0 u1 v1 u2 v2 u3 v3, px), of RAW eye-in-hand image coordinates. Raw image motion is the target's
// motion plus the camera's own. The camera's share is known to the controller (it commands the joints), so
// update() takes it as an optional known input: ego_shift_px = the image displacement the camera's motion
// caused since the previous frame (e.g. J_img(q) * (q(k) - q(k-1)) from control/). With it, the filter's
// velocity and acceleration states describe the TARGET's motion in the image only, and eq. (6)'s
// prediction is "where the corner will be next frame if the camera stops". With ego_shift_px = 0 (the
// default) the states describe the total image motion, as in the paper.
//
// Filter, per coordinate, state X = [x, x', x'']^T, known input u = ego shift (enters the position only):
//   X-(k) = A X^(k-1) + [u(k), 0, 0]^T                       time update (eq. 1 mean)
//   X^(k) = X-(k) + G (y(k) - C X-(k))                        (3), with eq. (3)'s "k-a" read as k-1
//   G     = P C^T V^-1 (P a-posteriori)                       (4); steady state from the discrete Riccati
//           equation (discrete form of eq. 5), or time-varying: P- = A P A^T + B W B^T, G =
//           P-C^T(CP-C^T+V)^-1
//   x_p   = [1 Ts Ts^2/2] X^(k)                               (6), one-step-ahead prediction
// A corner that is not visible is predicted only (X^ = X-). After more than max_missed_frames frames in a
// row without a measurement, its track is dropped and re-initialised from its next measurement (x = y,
// x' = x'' = 0).
#pragma once

#include <Eigen/Core>
#include <array>

#include "perception/corner_measurement.h"
#include "perception/kalman_model.h"

namespace vsgrasp::perception {

enum class KalmanGainMode {
  kSteadyState,  // constant gain from the discrete algebraic Riccati equation
  kTimeVarying,  // covariance propagated every frame from the initial covariance
};

struct KalmanConfig {
  double ts_s = 0.02;               // Ts, s (paper: 0.02)
  double process_std_pxps2 = 2.0;   // sqrt(W): std of the per-step acceleration increment w, px/s^2
  double measurement_std_px = 0.5;  // sqrt(V): corner measurement noise, px
  KalmanGainMode mode = KalmanGainMode::kSteadyState;
  int max_missed_frames = 10;  // a track survives this many frames in a row without a measurement
  // time-varying mode: initial covariance diag(V, sigma_v0^2, sigma_a0^2) at (re-)initialisation
  double initial_velocity_std_pxps = 100.0;
  double initial_accel_std_pxps2 = 100.0;
};

/// Checks a config; throws KalmanError naming the bad field.
void validate(const KalmanConfig& config);

/// One coordinate's filter (used by CornerPredictor; public for tests).
class CaKalman1d {
 public:
  CaKalman1d() = default;
  /// model: eq. (1)-(2); gain: the steady-state gain (used in kSteadyState mode).
  CaKalman1d(const CaModel* model, const KalmanConfig* config, const Eigen::Vector3d* steady_gain);

  /// (Re-)initialises at measurement y: X = [y, 0, 0], P = diag(V, sigma_v0^2, sigma_a0^2).
  void initialise(double y_px);
  /// Time update with known position input u (px): X- = A X + [u 0 0]^T (and P- in time-varying mode).
  void predict(double u_px = 0.0);
  /// Measurement update of eq. (3)-(4) after predict().
  void correct(double y_px);

  const Eigen::Vector3d& state() const { return x_; }
  const Eigen::Matrix3d& covariance() const { return p_; }
  /// Eq. (6): one-step-ahead position [1 Ts Ts^2/2] X^.
  double one_step_prediction() const;
  /// The gain used by the last correct() (steady-state gain in kSteadyState mode).
  const Eigen::Vector3d& last_gain() const { return g_; }

 private:
  const CaModel* model_ = nullptr;
  const KalmanConfig* config_ = nullptr;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d p_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g_ = Eigen::Vector3d::Zero();
};

/// What the predictor reports after each frame. Arrays indexed like CornerMeasurement.
struct CornerPrediction {
  double time_s = 0.0;
  std::array<bool, kNumCorners> tracked{};   // the corner has a live track (estimates below are valid)
  std::array<bool, kNumCorners> measured{};  // it was measured in this frame (else predicted only)
  std::array<Eigen::Vector2d, kNumCorners> position_px{};    // C X^(k): filtered current position
  std::array<Eigen::Vector2d, kNumCorners> velocity_pxps{};  // estimated x' (target only if ego given)
  std::array<Eigen::Vector2d, kNumCorners> predicted_px{};   // eq. (6): position at k+1, camera stopped
  int num_tracked() const;
};

/// Eight CA filters for the four corners (see the file comment).
class CornerPredictor {
 public:
  /// Throws KalmanError on an invalid config.
  explicit CornerPredictor(const KalmanConfig& config = {});
  CornerPredictor(const CornerPredictor&) = delete;  // filters point at model_/config_
  CornerPredictor& operator=(const CornerPredictor&) = delete;

  /// Processes one frame. ego_shift_px (8: u0 v0 .. u3 v3, px): image displacement caused by the camera's
  /// own motion since the previous frame (0 = track raw image motion). Frames are expected every Ts; a gap
  /// of n Ts runs n time updates (the ego shift is applied in the first) and counts n-1 missed frames.
  /// Throws KalmanError if time_s is not finite or does not increase.
  const CornerPrediction& update(
      const CornerMeasurement& measurement,
      const Eigen::Matrix<double, 8, 1>& ego_shift_px = Eigen::Matrix<double, 8, 1>::Zero());
  /// Drops all tracks (e.g. after the target was lost or at a new episode).
  void reset();

  const CornerPrediction& last() const { return out_; }
  const CaModel& model() const { return model_; }
  const KalmanConfig& config() const { return config_; }
  /// Steady-state gain G (3) of eq. (3)-(4) from the discrete Riccati equation.
  const Eigen::Vector3d& steady_state_gain() const { return gain_; }
  /// Filter of coordinate c (0..7 = u0 v0 .. u3 v3).
  const CaKalman1d& filter(int c) const { return filters_.at(c); }

 private:
  KalmanConfig config_;
  CaModel model_;
  Eigen::Vector3d gain_;
  std::array<CaKalman1d, 2 * kNumCorners> filters_;
  std::array<int, kNumCorners> missed_{};
  bool has_time_ = false;
  CornerPrediction out_;
};

}  // namespace vsgrasp::perception
