#include "perception/kalman_model.h"

#include <Eigen/LU>
#include <cmath>
#include <string>

namespace vsgrasp::perception {
namespace {

void check_noise(double w_var, double v_var) {
  if (!(std::isfinite(w_var) && w_var > 0.0))
    throw KalmanError("Kalman: process noise variance W must be finite and > 0, got " +
                      std::to_string(w_var) + " (px/s^2)^2; set KalmanConfig::process_std_pxps2 > 0");
  if (!(std::isfinite(v_var) && v_var > 0.0))
    throw KalmanError("Kalman: measurement noise variance V must be finite and > 0, got " +
                      std::to_string(v_var) + " px^2; set KalmanConfig::measurement_std_px > 0");
}

}  // namespace

CaModel CaModel::make(double ts_s) {
  if (!(std::isfinite(ts_s) && ts_s > 0.0))
    throw KalmanError("Kalman: sampling time Ts must be finite and > 0, got " + std::to_string(ts_s) + " s");
  CaModel m;
  m.ts_s = ts_s;
  const double h2 = 0.5 * ts_s * ts_s;
  // eq. (1)-(2)
  m.A << 1.0, ts_s, h2, 0.0, 1.0, ts_s, 0.0, 0.0, 1.0;
  m.B << h2, ts_s, 1.0;
  m.C << 1.0, 0.0, 0.0;
  return m;
}

Eigen::Matrix3d posterior_covariance(const CaModel& model, const Eigen::Matrix3d& p_prior, double v_var) {
  const Eigen::Vector3d pct = p_prior * model.C.transpose();
  const double s = (model.C * pct)(0) + v_var;
  Eigen::Matrix3d p = p_prior - pct * pct.transpose() / s;
  return 0.5 * (p + p.transpose());
}

Eigen::Vector3d kalman_gain(const CaModel& model, const Eigen::Matrix3d& p_prior, double v_var) {
  const Eigen::Vector3d pct = p_prior * model.C.transpose();
  return pct / ((model.C * pct)(0) + v_var);
}

RiccatiIteration iterate_riccati(const CaModel& model, double w_var, double v_var, const Eigen::Matrix3d& p0,
                                 int max_iterations, double rel_tol) {
  check_noise(w_var, v_var);
  const Eigen::Matrix3d q = model.B * w_var * model.B.transpose();
  RiccatiIteration out;
  Eigen::Matrix3d p = p0;
  for (int k = 0; k < max_iterations; ++k) {
    // measurement update, then time update
    Eigen::Matrix3d next = model.A * posterior_covariance(model, p, v_var) * model.A.transpose() + q;
    next = 0.5 * (next + next.transpose());
    const double change = (next - p).cwiseAbs().maxCoeff();
    p = next;
    out.iterations = k + 1;
    if (change <= rel_tol * p.cwiseAbs().maxCoeff()) {
      out.converged = true;
      break;
    }
  }
  out.p_prior = p;
  return out;
}

Eigen::Matrix3d solve_dare_doubling(const CaModel& model, double w_var, double v_var) {
  check_noise(w_var, v_var);
  // Filter DARE = control DARE of the dual system (A^T, C^T, Q = B W B^T, R = V). SDA:
  //   A_{k+1} = A_k (I + G_k H_k)^-1 A_k,  G_{k+1} = G_k + A_k (I + G_k H_k)^-1 G_k A_k^T,
  //   H_{k+1} = H_k + A_k^T H_k (I + G_k H_k)^-1 A_k,   H_k -> P-.
  Eigen::Matrix3d ak = model.A.transpose();
  Eigen::Matrix3d gk = model.C.transpose() * (1.0 / v_var) * model.C;
  Eigen::Matrix3d hk = model.B * w_var * model.B.transpose();
  const Eigen::Matrix3d eye = Eigen::Matrix3d::Identity();
  for (int k = 0; k < 200; ++k) {
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(eye + gk * hk);
    const Eigen::Matrix3d w1 = lu.solve(ak);  // (I + G H)^-1 A
    const Eigen::Matrix3d w2 = lu.solve(gk);  // (I + G H)^-1 G
    const Eigen::Matrix3d hw = hk * w1;       // H (I + G H)^-1 A, since (I+HG)^-1 H = H (I+GH)^-1
    const Eigen::Matrix3d a_next = ak * w1;
    Eigen::Matrix3d g_next = gk + ak * w2 * ak.transpose();
    Eigen::Matrix3d h_next = hk + ak.transpose() * hw;
    g_next = 0.5 * (g_next + g_next.transpose());
    h_next = 0.5 * (h_next + h_next.transpose());
    const double change = (h_next - hk).cwiseAbs().maxCoeff();
    ak = a_next;
    gk = g_next;
    hk = h_next;
    if (!hk.allFinite()) break;
    // A_k -> (closed-loop matrix)^(2^k): once it is negligible H no longer changes
    if (ak.cwiseAbs().maxCoeff() < 1e-14 || change == 0.0) return hk;
  }
  throw KalmanError("Kalman: the doubling solution of the discrete Riccati equation did not converge (W = " +
                    std::to_string(w_var) + ", V = " + std::to_string(v_var) +
                    "); use noise variances within a few decades of each other");
}

Eigen::Vector3d steady_state_gain(const CaModel& model, double w_var, double v_var) {
  return kalman_gain(model, solve_dare_doubling(model, w_var, v_var), v_var);
}

}  // namespace vsgrasp::perception
