// Numerical helpers of the servo: a damped SVD pseudo-inverse and whole-vector speed saturation.
#pragma once

#include <Eigen/Core>

#include "control/arm_types.h"

namespace vsgrasp::control {

/// Damped least-squares pseudo-inverse via SVD, J = U S V^T:  J+ = V diag(s_i / (s_i^2 + mu^2)) U^T.
/// Damping switches on smoothly near a singularity (Chiaverini's scheme): with s_min the smallest singular
/// value, mu^2 = max_damping^2 (1 - (s_min / sigma_threshold)^2) when s_min < sigma_threshold, else 0 (plain
/// pseudo-inverse). Singular values below 1e-12 s_max are treated as 0.
struct DampedPinv {
  Eigen::MatrixXd pinv;  // cols(J) x rows(J)
  double sigma_min = 0.0, sigma_max = 0.0;
  double damping = 0.0;  // mu
};
/// Throws std::invalid_argument on an empty or non-finite J or negative thresholds.
DampedPinv damped_pinv(const Eigen::MatrixXd& j, double sigma_threshold, double max_damping);

/// Whole-vector saturation: if any |qdot_i| > max_i, scale the whole vector by min_i max_i/|qdot_i| so the
/// direction is kept. Returns the scale applied (1 = unchanged). max_i must be > 0.
double saturate_whole_vector(Vector5d* qdot, const Vector5d& max_radps);

}  // namespace vsgrasp::control
