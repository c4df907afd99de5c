#include "control/image_features.h"

#include <limits>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "perception/polygon_geometry.h"

namespace vsgrasp::control {

Eigen::Vector2d project_px(const PinholeIntrinsics& k, const Eigen::Vector3d& p) {
  const auto uv = project_optical(k, p);
  if (!uv)
    throw std::invalid_argument(
        "project_px: point is not in front of the camera (z = " + std::to_string(p.z()) + " m)");
  return *uv;
}

PointInteraction point_interaction(double x, double y, double z) {
  if (!(z > 0.0))
    throw std::invalid_argument("point_interaction: depth must be > 0, got " + std::to_string(z) + " m");
  PointInteraction l;
  l << -1.0 / z, 0.0, x / z, x * y, -(1.0 + x * x), y,  //
      0.0, -1.0 / z, y / z, 1.0 + y * y, -x * y, -x;
  return l;
}

PointInteraction point_interaction_px(const PinholeIntrinsics& k, const Eigen::Vector2d& px, double z) {
  const Eigen::Vector2d n = normalised(k, px);
  PointInteraction l = point_interaction(n.x(), n.y(), z);
  l.row(0) *= k.fx;
  l.row(1) *= k.fy;
  return l;
}

double mean_corner_error_px(const Corners2d& s, const Corners2d& ref,
                            const std::array<bool, kNumCorners>& use) {
  // eq. (14)
  double sum = 0.0;
  int n = 0;
  for (int i = 0; i < kNumCorners; ++i) {
    if (!use[i]) continue;
    sum += (s[i] - ref[i]).norm();
    ++n;
  }
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();  // no point: undefined
}

std::array<int, kNumCorners> clockwise_order(const Corners2d& px) {
  return perception::geometry::clockwise_order(px);
}

double depth_from_apparent_size(const PinholeIntrinsics& k, const Corners2d& px, double edge_m) {
  const std::array<int, kNumCorners> o = clockwise_order(px);
  double sum = 0.0;
  for (int i = 0; i < kNumCorners; ++i) sum += (px[o[i]] - px[o[(i + 1) % kNumCorners]]).norm();
  const double mean_edge_px = sum / kNumCorners;
  if (!(mean_edge_px > 1e-6) || !(edge_m > 0.0))
    throw std::invalid_argument("depth_from_apparent_size: degenerate corners (mean edge " +
                                std::to_string(mean_edge_px) + " px) or edge " + std::to_string(edge_m) +
                                " m");
  return std::sqrt(k.fx * k.fy) * edge_m / mean_edge_px;
}

}  // namespace vsgrasp::control
