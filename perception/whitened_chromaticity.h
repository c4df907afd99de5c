// Colour by chromaticity (r, g, b)/(r + g + b) under white light: a lit surface's chromaticity moves from its
// body colour's towards grey (white ambient light and highlights add grey). The top-colour detector's
// segmentation and the scenario's colour checks measure distances to that segment.
#pragma once

#include <Eigen/Core>

#include <algorithm>

namespace vsgrasp::perception {

/// Distance of chromaticity q from the segment chroma → chroma + max_whitening · (grey − chroma);
/// max_whitening 0: from chroma itself.
inline double distance_to_whitened(const Eigen::Vector3d& q, const Eigen::Vector3d& chroma,
                                   double max_whitening) {
  const Eigen::Vector3d to_grey = Eigen::Vector3d::Constant(1.0 / 3.0) - chroma;
  if (!(max_whitening > 0) || to_grey.squaredNorm() == 0) return (q - chroma).norm();
  const double t = std::clamp((q - chroma).dot(to_grey) / to_grey.squaredNorm(), 0.0, max_whitening);
  return (q - chroma - t * to_grey).norm();
}

}  // namespace vsgrasp::perception
