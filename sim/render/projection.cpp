#include "sim/render/projection.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace vsgrasp::render {

Intrinsics Intrinsics::from_vertical_fov(int width, int height, double fov_y_rad, double near_m,
                                         double far_m) {
  if (!(fov_y_rad > 0.0 && fov_y_rad < std::numbers::pi)) {
    std::ostringstream msg;
    msg << "Intrinsics::from_vertical_fov: fov_y_rad must be in (0, pi), got " << fov_y_rad
        << " (pass radians, not degrees)";
    throw std::invalid_argument(msg.str());
  }
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fy = (height / 2.0) / std::tan(fov_y_rad / 2.0);
  k.fx = k.fy;  // square pixels
  k.cx = (width - 1) / 2.0;
  k.cy = (height - 1) / 2.0;
  k.near_m = near_m;
  k.far_m = far_m;
  check_intrinsics(k);
  return k;
}

void check_intrinsics(const Intrinsics& k) {
  std::ostringstream msg;
  if (k.width <= 0 || k.height <= 0)
    msg << "image size must be positive, got " << k.width << "x" << k.height;
  else if (!(k.fx > 0.0) || !(k.fy > 0.0))
    msg << "focal lengths must be positive, got fx=" << k.fx << " fy=" << k.fy;
  else if (!(k.near_m > 0.0) || !(k.far_m > k.near_m))
    msg << "clip planes need 0 < near_m < far_m, got near_m=" << k.near_m << " far_m=" << k.far_m;
  else if (!std::isfinite(k.cx) || !std::isfinite(k.cy))
    msg << "principal point must be finite, got cx=" << k.cx << " cy=" << k.cy;
  else
    return;
  throw std::invalid_argument("render::Intrinsics: " + msg.str());
}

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
  const Eigen::Vector3d p_c = camera.world_T_optical.inverse() * p_w;
  if (!(p_c.z() > 0.0)) return std::nullopt;
  const Intrinsics& k = camera.intrinsics;
  return Eigen::Vector2d(k.fx * p_c.x() / p_c.z() + k.cx, k.fy * p_c.y() / p_c.z() + k.cy);
}

double depth_from_window(double d, double near_m, double far_m) {
  const double z_ndc = 2.0 * d - 1.0;
  return 2.0 * far_m * near_m / ((far_m + near_m) - z_ndc * (far_m - near_m));
}

}  // namespace vsgrasp::render
