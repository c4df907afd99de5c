#include "sim/render/projection.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace vsgrasp::render {

Eigen::Matrix4d gl_projection(const Intrinsics& k) {
  check_intrinsics(k);
  const double w = k.width, h = k.height, n = k.near_m, f = k.far_m;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * k.fx / w;
  p(1, 1) = 2.0 * k.fy / h;
  p(0, 2) = 1.0 - 2.0 * (k.cx + 0.5) / w;
  p(1, 2) = 2.0 * (k.cy + 0.5) / h - 1.0;
  p(2, 2) = -(f + n) / (f - n);
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = -1.0;
  return p;
}

Eigen::Matrix4d gl_view(const Eigen::Isometry3d& world_T_optical) {
  Eigen::Matrix4d flip = Eigen::Matrix4d::Identity();
  flip(1, 1) = -1.0;
  flip(2, 2) = -1.0;
  return flip * world_T_optical.inverse().matrix();
}

std::optional<Eigen::Vector2d> project(const Camera& camera, const Eigen::Vector3d& p_w) {
  return project_optical(camera.intrinsics, camera.world_T_optical.inverse() * p_w);
}

double depth_from_window(double d, double near_m, double far_m) {
  const double z_ndc = 2.0 * d - 1.0;
  return 2.0 * far_m * near_m / ((far_m + near_m) - z_ndc * (far_m - near_m));
}

}  // namespace vsgrasp::render
