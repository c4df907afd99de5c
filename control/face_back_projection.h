// Where the cube's top face is, from its four image corners, the camera intrinsics, the camera pose from the
// arm's forward kinematics of the measured joints, and two known facts of the object model: the face is
// horizontal (normal = world z) and its edges are sx, sy (docs/design.md §1: only perception output, the
// robot's own readings and models). Used for per-corner depths in the interaction matrix and the ego-motion
// compensation of the Kalman filter, and by the grasp stage (descent height, predict-only end of the
// descent).
//
// Back-projection: corner i's ray in the base frame is r_i = R_bc (x_i, y_i, 1)^T with (x_i, y_i) the
// normalised image coordinates. On the horizontal plane H below the camera the corner is
//   P_i = c + H w_i,   w_i = r_i / (-r_i,z)   (requires r_i,z < 0: the ray points down),
// and its depth along the optical axis is Z_i = H / (-r_i,z) (the ray has unit optical z). The face's
// perimeter is 2 (sx + sy) = H sum_i |w_{i+1} - w_i| (corners in cyclic order), which gives H - exact for
// any camera orientation, unlike the apparent-size estimate that assumes a face parallel to the image.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "control/image_features.h"
#include "control/pregrasp.h"

namespace vsgrasp::control {

struct FaceEstimate {
  bool valid = false;
  double camera_height_m = 0.0;                          // H: camera centre above the face plane
  double top_z_m = 0.0;                                  // plane height in the base frame (c_z - H)
  std::array<double, kNumCorners> depth_m{};             // Z_i along the optical axis, indexed like the input
  std::array<Eigen::Vector3d, kNumCorners> corners_m{};  // base frame, indexed like the input
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();    // mean of the corners
};

/// Full estimate from four corners (any index order; the perimeter uses their clockwise order on screen).
/// Invalid (valid = false) when a ray does not point down or the corners are degenerate.
FaceEstimate estimate_horizontal_face(const Eigen::Isometry3d& base_T_camera, const PinholeIntrinsics& k,
                                      const Corners2d& px, const CubeModel& cube);

/// Depth Z along the optical axis of the point seen at px on the horizontal plane z = plane_z_m (base
/// frame); std::nullopt-like NaN when the ray does not hit the plane in front of the camera.
double depth_on_plane(const Eigen::Isometry3d& base_T_camera, const PinholeIntrinsics& k,
                      const Eigen::Vector2d& px, double plane_z_m);

/// The base-frame point seen at px on the plane z = plane_z_m (NaN vector when the ray misses it).
Eigen::Vector3d point_on_plane(const Eigen::Isometry3d& base_T_camera, const PinholeIntrinsics& k,
                               const Eigen::Vector2d& px, double plane_z_m);

}  // namespace vsgrasp::control
