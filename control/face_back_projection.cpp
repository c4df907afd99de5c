#include "control/face_back_projection.h"

#include <cmath>
#include <limits>

namespace vsgrasp::control {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Eigen::Vector3d ray_in_base(const Eigen::Isometry3d& base_T_camera, const PinholeIntrinsics& k,
                            const Eigen::Vector2d& px) {
  const Eigen::Vector2d xy = normalised(k, px);
  return base_T_camera.linear() * Eigen::Vector3d(xy.x(), xy.y(), 1.0);
}

}  // namespace

FaceEstimate estimate_horizontal_face(const Eigen::Isometry3d& base_T_camera, const PinholeIntrinsics& k,
                                      const Corners2d& px, const CubeModel& cube) {
  FaceEstimate f;
  std::array<Eigen::Vector3d, kNumCorners> w;
  std::array<double, kNumCorners> down{};
  for (int i = 0; i < kNumCorners; ++i) {
    if (!px[i].allFinite()) return f;
    const Eigen::Vector3d r = ray_in_base(base_T_camera, k, px[i]);
    if (!(r.z() < -1e-6)) return f;  // the ray must point down to meet a plane below the camera
    down[i] = -r.z();
    w[i] = r / down[i];
  }
  // perimeter 2 (sx + sy) = H * sum |w_{i+1} - w_i| over the corners in cyclic order
  const std::array<int, kNumCorners> o = clockwise_order(px);
  double perimeter_w = 0.0;
  for (int i = 0; i < kNumCorners; ++i) perimeter_w += (w[o[(i + 1) % kNumCorners]] - w[o[i]]).norm();
  if (!(perimeter_w > 1e-9)) return f;
  const double h = 2.0 * (cube.size_m.x() + cube.size_m.y()) / perimeter_w;
  f.valid = true;
  f.camera_height_m = h;
  f.top_z_m = base_T_camera.translation().z() - h;
  f.centre_m.setZero();
  for (int i = 0; i < kNumCorners; ++i) {
    f.depth_m[i] = h / down[i];
    f.corners_m[i] = base_T_camera.translation() + h * w[i];
    f.centre_m += 0.25 * f.corners_m[i];
  }
  return f;
}

double depth_on_plane(const Eigen::Isometry3d& base_T_camera, const PinholeIntrinsics& k,
                      const Eigen::Vector2d& px, double plane_z_m) {
  const Eigen::Vector3d r = ray_in_base(base_T_camera, k, px);
  const double h = base_T_camera.translation().z() - plane_z_m;
  if (!(r.z() < -1e-6) || !(h > 0.0)) return kNaN;
  return h / -r.z();
}

Eigen::Vector3d point_on_plane(const Eigen::Isometry3d& base_T_camera, const PinholeIntrinsics& k,
                               const Eigen::Vector2d& px, double plane_z_m) {
  const double z = depth_on_plane(base_T_camera, k, px, plane_z_m);
  if (!std::isfinite(z)) return Eigen::Vector3d::Constant(kNaN);
  return base_T_camera.translation() + z * ray_in_base(base_T_camera, k, px);
}

}  // namespace vsgrasp::control
