#include "common/reach_band.h"

#include <cmath>
#include <numbers>

namespace vsgrasp {

bool ReachBand::contains(const Eigen::Vector2d& p) const {
  const double r = p.norm();
  const double azimuth_deg = std::atan2(p.y(), p.x()) / (std::numbers::pi / 180.0);
  return r >= min_radius_m && r <= max_radius_m && std::abs(azimuth_deg) <= max_azimuth_deg;
}

double ReachBand::stroke(const Eigen::Vector2d& p, const Eigen::Vector2d& d) const {
  constexpr double kStep = 0.001, kMax = 2.0;
  double in = 0;
  while (in + kStep <= kMax && contains(p + d * (in + kStep))) in += kStep;
  double out = in + kStep;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (in + out);
    (contains(p + d * mid) ? in : out) = mid;
  }
  return in;
}

}  // namespace vsgrasp
