#include "control/shuttle_prediction.h"

#include <cmath>

namespace vsgrasp::control {
namespace {

constexpr int kMaxPastEdgeMm = 50;  // farther past the edge, the motion is no shuttle's

}  // namespace

std::optional<Eigen::Vector2d> shuttle_position(const ReachBand& band, const Eigen::Vector2d& centre,
                                                const Eigen::Vector2d& velocity, double dt_s) {
  const double speed = velocity.norm();
  if (speed < 1e-4 || !(dt_s >= 0)) return std::nullopt;
  const Eigen::Vector2d d = velocity / speed;
  Eigen::Vector2d c = centre;
  double travelled = speed * dt_s;
  for (int mm = 1; !band.contains(c); ++mm) {
    if (mm > kMaxPastEdgeMm) return std::nullopt;
    c -= 0.001 * d;
    travelled += 0.001;
  }
  const double ahead = band.stroke(c, d), behind = band.stroke(c, -d);
  const double stroke = ahead + behind;
  if (stroke < 1e-3) return std::nullopt;
  // a triangle wave over [−behind, ahead], starting at 0 towards +d
  const double w = std::fmod(travelled + behind, 2.0 * stroke);
  const double along = (w <= stroke ? w : 2.0 * stroke - w) - behind;
  return c + along * d;
}

}  // namespace vsgrasp::control
