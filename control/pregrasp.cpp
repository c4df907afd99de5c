#include "control/pregrasp.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace vsgrasp::control {

std::array<Eigen::Vector3d, kNumCorners> top_face_corners(const CubeModel& cube) {
  const double hx = 0.5 * cube.size_m.x(), hy = 0.5 * cube.size_m.y();
  return {Eigen::Vector3d(-hx, -hy, 0), Eigen::Vector3d(hx, -hy, 0), Eigen::Vector3d(hx, hy, 0),
          Eigen::Vector3d(-hx, hy, 0)};
}

Eigen::Isometry3d pregrasp_top_T_tcp(double h) {
  if (!(h > 0.0))
    throw std::invalid_argument("pre-grasp TCP height above the cube top must be > 0, got " +
                                std::to_string(h) + " m");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = Eigen::Vector3d(0, 0, -1);
  t.linear().col(1) = Eigen::Vector3d(1, 0, 0);
  t.linear().col(2) = Eigen::Vector3d(0, -1, 0);
  t.translation() = Eigen::Vector3d(0, 0, h);
  return t;
}

ReferenceFeatures reference_features(const ArmKinematics& arm, const PinholeIntrinsics& k,
                                     const CubeModel& cube, double h) {
  check_intrinsics(k);
  if (!(cube.size_m.minCoeff() > 0.0)) throw std::invalid_argument("cube size must be > 0 in x, y and z");
  ReferenceFeatures ref;
  ref.top_T_camera = pregrasp_top_T_tcp(h) * arm.tcp_T_camera();
  const Eigen::Isometry3d camera_T_top = ref.top_T_camera.inverse();
  Corners2d px;
  std::array<double, kNumCorners> z{};
  const auto corners = top_face_corners(cube);
  for (int i = 0; i < kNumCorners; ++i) {
    const Eigen::Vector3d pc = camera_T_top * corners[i];
    if (!(pc.z() > 0.0))
      throw std::invalid_argument("reference features: cube corner behind the camera at pre-grasp height " +
                                  std::to_string(h) + " m");
    px[i] = project_px(k, pc);
    z[i] = pc.z();
    if (px[i].x() < 0 || px[i].y() < 0 || px[i].x() > k.width - 1 || px[i].y() > k.height - 1)
      throw std::invalid_argument(
          "reference features: cube corner at (" + std::to_string(px[i].x()) + ", " +
          std::to_string(px[i].y()) + ") px is outside the " + std::to_string(k.width) + "x" +
          std::to_string(k.height) + " image at pre-grasp height " + std::to_string(h) +
          " m (the camera sits beside the approach axis, tilted toward it); widen the field of view, "
          "or try another height");
  }
  const std::array<int, kNumCorners> o = clockwise_order(px);
  for (int i = 0; i < kNumCorners; ++i) {
    ref.px[i] = px[o[i]];
    ref.corner_depth_m[i] = z[o[i]];
  }
  // depth of the top-face plane along the optical axis: the camera origin's distance to the plane over
  // the cosine between the optical axis and the plane normal (= 1 for the vertical hand)
  const Eigen::Vector3d axis_in_top = ref.top_T_camera.linear().col(2);
  ref.depth_m = ref.top_T_camera.translation().z() / -axis_in_top.z();
  return ref;
}

IkResult pregrasp_ik(const TopDownIk& ik, const CubeModel& cube, const Eigen::Vector3d& top_center_m,
                     double cube_yaw_rad, double h, double current_q5_rad) {
  const bool square = std::abs(cube.size_m.x() - cube.size_m.y()) < 1e-9;
  const Eigen::Vector3d tcp = top_center_m + Eigen::Vector3d(0, 0, h);
  return ik.solve(tcp, cube_yaw_rad, current_q5_rad, square ? std::numbers::pi / 2 : std::numbers::pi);
}

}  // namespace vsgrasp::control
