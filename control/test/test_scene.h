// Shared tiny scene for control tests: the project's RV-M2 model, a 640x480 60 deg camera, the paper's cube.
#pragma once

#include <cmath>
#include <numbers>

#include "control/arm_kinematics.h"
#include "control/pregrasp.h"
#include "perception/corner_measurement.h"
#include "sim/render/scene.h"

namespace vsgrasp::control::test {

inline render::Intrinsics camera_640x480() {
  render::Intrinsics k;
  k.width = 640;
  k.height = 480;
  k.fy = 240.0 / std::tan(std::numbers::pi / 6);  // 60 deg vertical field of view
  k.fx = k.fy;
  k.cx = 319.5;
  k.cy = 239.5;
  return k;
}

inline const ArmKinematics& arm() {
  static const ArmKinematics a = ArmKinematics::rvm2();
  return a;
}

/// Pose of the cube's top frame (centre of the top face, z up) with yaw about z.
inline Eigen::Isometry3d top_pose(const Eigen::Vector3d& top_center, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = top_center;
  return t;
}

/// What an ideal corner detector would report: the top-face corners projected from the camera at q, in
/// the fixed order of top_face_corners (stable indices); invisible if behind the camera or off the image.
inline perception::CornerMeasurement observe(const ArmKinematics& a, const render::Intrinsics& k,
                                             const CubeModel& cube, const Vector5d& q,
                                             const Eigen::Isometry3d& world_T_top, double time_s) {
  perception::CornerMeasurement m;
  m.time_s = time_s;
  const Eigen::Isometry3d camera_T_top = a.base_T_camera(q).inverse() * world_T_top;
  const auto corners = top_face_corners(cube);
  for (int i = 0; i < perception::kNumCorners; ++i) {
    const Eigen::Vector3d pc = camera_T_top * corners[i];
    m.visible[i] = false;
    if (pc.z() <= 0) continue;
    m.px[i] = Eigen::Vector2d(k.fx * pc.x() / pc.z() + k.cx, k.fy * pc.y() / pc.z() + k.cy);
    m.visible[i] =
        m.px[i].x() >= 0 && m.px[i].y() >= 0 && m.px[i].x() <= k.width - 1 && m.px[i].y() <= k.height - 1;
  }
  return m;
}

}  // namespace vsgrasp::control::test
