// The paper's constant-acceleration model for one image coordinate (Jun & Sim, section 2, eq. 1-2) and the
// discrete Riccati equation that gives its steady-state Kalman gain (eq. 4-5, discrete form; docs/design.md
// section 7). Pure maths on 3x3 matrices; the multi-corner filter is kalman_predictor.h.
#pragma once

#include <Eigen/Core>
#include <stdexcept>

namespace vsgrasp::perception {

/// Misuse of the Kalman model or predictor (bad parameters, non-increasing time). The message names the
/// value and the remedy.
class KalmanError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Constant-acceleration model of one coordinate, state X = [x, x', x'']^T (px, px/s, px/s^2):
///   X(k+1) = A X(k) + B w(k)                    (1)
///   y(k)   = C X(k) + v(k)                      (2)
///   A = [1 Ts Ts^2/2; 0 1 Ts; 0 0 1],  B = [Ts^2/2, Ts, 1]^T,  C = [1 0 0]
/// w ~ N(0, W): per-step increment of the acceleration (px/s^2) - Bar-Shalom's "discrete Wiener process
/// acceleration" model; v ~ N(0, V): measurement noise (px).
struct CaModel {
  double ts_s = 0.02;
  Eigen::Matrix3d A;
  Eigen::Vector3d B;
  Eigen::RowVector3d C;

  /// Builds A, B, C of eq. (1)-(2). Throws KalmanError unless ts_s is finite and > 0.
  static CaModel make(double ts_s);

  /// Row of eq. (6): [1, Ts, Ts^2/2] = C A, the one-step-ahead position predictor.
  Eigen::RowVector3d one_step_row() const { return C * A; }
};

/// Result of iterating the discrete Riccati recursion.
struct RiccatiIteration {
  Eigen::Matrix3d p_prior;  // fixed point P- (a-priori covariance), px^2, (px/s)^2 ...
  int iterations = 0;
  bool converged = false;
};

/// Iterates the filter Riccati recursion (a-priori form)
///   P-(k+1) = A [P- - P- C^T (C P- C^T + V)^-1 C P-] A^T + B W B^T
/// from p0 until max |dP_ij| <= rel_tol * max |P_ij| or max_iterations. W (px/s^2)^2 and V px^2 must be
/// > 0 and finite; throws KalmanError otherwise.
RiccatiIteration iterate_riccati(const CaModel& model, double w_var, double v_var, const Eigen::Matrix3d& p0,
                                 int max_iterations = 1000000, double rel_tol = 1e-15);

/// Solves the discrete algebraic Riccati equation (the discrete counterpart of the paper's eq. 5)
///   P = A [P - P C^T (C P C^T + V)^-1 C P] A^T + B W B^T
/// for the stabilising a-priori covariance P- with the structure-preserving doubling algorithm (Chu, Fan,
/// Lin 2005; quadratic convergence, ~10-30 iterations). Throws KalmanError on bad W, V or no convergence.
Eigen::Matrix3d solve_dare_doubling(const CaModel& model, double w_var, double v_var);

/// A-posteriori covariance from the a-priori one: P+ = P- - P- C^T (C P- C^T + V)^-1 C P-.
Eigen::Matrix3d posterior_covariance(const CaModel& model, const Eigen::Matrix3d& p_prior, double v_var);

/// Kalman gain G (3x1) of eq. (3). Eq. (4), G = P C^T V^-1, holds with P the a-POSTERIORI covariance;
/// this computes the equivalent G = P- C^T (C P- C^T + V)^-1 from the a-priori one (tested equal).
Eigen::Vector3d kalman_gain(const CaModel& model, const Eigen::Matrix3d& p_prior, double v_var);

/// Steady-state gain G of eq. (3)-(4): kalman_gain(solve_dare_doubling(...)).
Eigen::Vector3d steady_state_gain(const CaModel& model, double w_var, double v_var);

}  // namespace vsgrasp::perception
