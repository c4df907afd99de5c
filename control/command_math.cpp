#include "control/command_math.h"

#include <Eigen/SVD>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vsgrasp::control {

DampedPinv damped_pinv(const Eigen::MatrixXd& j, double sigma_threshold, double max_damping) {
  if (j.size() == 0 || !j.allFinite()) throw std::invalid_argument("damped_pinv: empty or non-finite matrix");
  if (!(sigma_threshold >= 0.0) || !(max_damping >= 0.0))
    throw std::invalid_argument("damped_pinv: sigma_threshold and max_damping must be >= 0, got " +
                                std::to_string(sigma_threshold) + ", " + std::to_string(max_damping));
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd s = svd.singularValues();
  DampedPinv out;
  out.sigma_max = s(0);
  out.sigma_min = s(s.size() - 1);
  double mu2 = 0.0;
  if (out.sigma_min < sigma_threshold) {
    const double r = out.sigma_min / sigma_threshold;
    mu2 = max_damping * max_damping * (1.0 - r * r);
  }
  out.damping = std::sqrt(mu2);
  Eigen::VectorXd inv(s.size());
  for (int i = 0; i < s.size(); ++i)
    inv(i) = s(i) <= 1e-12 * out.sigma_max ? 0.0 : s(i) / (s(i) * s(i) + mu2);
  out.pinv = svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose();
  return out;
}

double saturate_whole_vector(Vector5d* qdot, const Vector5d& max_radps) {
  double scale = 1.0;
  for (int i = 0; i < kNumArmJoints; ++i) {
    if (!(max_radps(i) > 0.0))
      throw std::invalid_argument("saturate_whole_vector: speed limit of joint " + std::to_string(i + 1) +
                                  " must be > 0, got " + std::to_string(max_radps(i)));
    const double a = std::abs((*qdot)(i));
    if (a > max_radps(i)) scale = std::min(scale, max_radps(i) / a);
  }
  *qdot *= scale;
  return scale;
}

}  // namespace vsgrasp::control
