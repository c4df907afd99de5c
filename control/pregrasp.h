// The pre-grasp pose and the reference features s* of the classical servo: the camera above the cube, the
// hand vertical, the jaws square to the cube's faces. s* follows from the cube's known size, the camera
// intrinsics and the hand-eye transform only - no ground truth (docs/design.md §1 and §9).
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "control/arm_kinematics.h"
#include "control/image_features.h"
#include "control/top_down_ik.h"

namespace vsgrasp::control {

/// The known object model (the paper's 50 x 50 x 30 mm cube); edge lengths along its own x, y, z.
struct CubeModel {
  Eigen::Vector3d size_m{0.05, 0.05, 0.03};
};

/// "Top" frame: origin at the centre of the cube's top face, z up, x and y along the cube's edges.
/// Top-face corners in that frame: (+-sx/2, +-sy/2, 0).
std::array<Eigen::Vector3d, kNumCorners> top_face_corners(const CubeModel& cube);

/// TCP pose in the top frame at the pre-grasp: TCP tcp_above_top_m straight above the face centre, hand x
/// (approach) pointing down, jaws (hand y) along the top frame's x edges: columns x = (0,0,-1),
/// y = (1,0,0), z = (0,-1,0). Throws std::invalid_argument unless tcp_above_top_m > 0.
Eigen::Isometry3d pregrasp_top_T_tcp(double tcp_above_top_m);

/// Reference features s* and their depth.
struct ReferenceFeatures {
  Corners2d px{};        // top-face corners at the pre-grasp, in clockwise_order (top-left first), px
  double depth_m = 0.0;  // camera -> top-face plane along the optical axis at the pre-grasp, m
  std::array<double, kNumCorners> corner_depth_m{};  // Z*_i of each corner of px (optical z), m
  Eigen::Isometry3d top_T_camera = Eigen::Isometry3d::Identity();
};

/// s*: projection of the top-face corners seen from top_T_camera = pregrasp_top_T_tcp * tcp_T_camera.
/// Throws std::invalid_argument if a corner is behind the camera or outside the image (raise the height).
ReferenceFeatures reference_features(const ArmKinematics& arm, const PinholeIntrinsics& k,
                                     const CubeModel& cube, double tcp_above_top_m);

/// Joint angles of the pre-grasp for a cube whose top-face centre is at top_center_m (base frame) with yaw
/// cube_yaw_rad about z: TCP tcp_above_top_m above it, jaws along the cube's edges (modulo 90 deg, or 180
/// deg when the top face is not square), J5 closest to current_q5_rad. For the oracle and tests.
IkResult pregrasp_ik(const TopDownIk& ik, const CubeModel& cube, const Eigen::Vector3d& top_center_m,
                     double cube_yaw_rad, double tcp_above_top_m, double current_q5_rad = 0.0);

}  // namespace vsgrasp::control
