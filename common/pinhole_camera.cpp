#include "common/pinhole_camera.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace vsgrasp {

PinholeIntrinsics PinholeIntrinsics::from_vertical_fov(int width, int height, double fov_y_rad, double near_m,
                                                       double far_m) {
  if (!(fov_y_rad > 0.0 && fov_y_rad < std::numbers::pi)) {
    std::ostringstream msg;
    msg << "Intrinsics::from_vertical_fov: fov_y_rad must be in (0, pi), got " << fov_y_rad
        << " (pass radians, not degrees)";
    throw std::invalid_argument(msg.str());
  }
  PinholeIntrinsics k;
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

void check_intrinsics(const PinholeIntrinsics& k) {
  std::ostringstream msg;
  if (k.width <= 0 || k.height <= 0)
    msg << "image size must be positive, got " << k.width << "x" << k.height;
  else if (!(k.fx > 0.0 && std::isfinite(k.fx)) || !(k.fy > 0.0 && std::isfinite(k.fy)))
    msg << "focal lengths must be positive and finite, got fx=" << k.fx << " fy=" << k.fy;
  else if (!(k.near_m > 0.0) || !(k.far_m > k.near_m))
    msg << "clip planes need 0 < near_m < far_m, got near_m=" << k.near_m << " far_m=" << k.far_m;
  else if (!std::isfinite(k.cx) || !std::isfinite(k.cy))
    msg << "principal point must be finite, got cx=" << k.cx << " cy=" << k.cy;
  else
    return;
  throw std::invalid_argument("camera intrinsics: " + msg.str());
}

std::optional<Eigen::Vector2d> project_optical(const PinholeIntrinsics& k, const Eigen::Vector3d& p_c) {
  if (!(p_c.z() > 0.0)) return std::nullopt;
  return Eigen::Vector2d(k.fx * p_c.x() / p_c.z() + k.cx, k.fy * p_c.y() / p_c.z() + k.cy);
}

Eigen::Vector2d normalised(const PinholeIntrinsics& k, const Eigen::Vector2d& uv) {
  return Eigen::Vector2d((uv.x() - k.cx) / k.fx, (uv.y() - k.cy) / k.fy);
}

bool in_image(const PinholeIntrinsics& k, const Eigen::Vector2d& uv, double margin_px) {
  return uv.x() >= margin_px && uv.y() >= margin_px && uv.x() <= k.width - 1 - margin_px &&
         uv.y() <= k.height - 1 - margin_px;
}

}  // namespace vsgrasp
