// The simulator's ground truth at a camera frame, as the stepping API reports it apart from the
// observation (runs/api/env.h): for judging, logs and tests, never for a controller.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>

namespace vsgrasp::runs {

/// The simulator's ground truth at the current camera frame: for judging, logs, tests and the labelled
/// `info` of the stepping API, never for a controller.
struct EpisodeTruth {
  double time_s = 0;
  Eigen::Isometry3d cube_pose = Eigen::Isometry3d::Identity();  // world_T_cube, centre
  Eigen::Vector3d cube_velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Isometry3d tcp_pose = Eigen::Isometry3d::Identity();  // world_T_tcp
  double left_force_n = 0, right_force_n = 0;                  // finger-cube normal forces
  double gripper_opening_m = 0;
  std::array<std::optional<Eigen::Vector2d>, 4> true_px;  // the cube's true top corners in the image
};

}  // namespace vsgrasp::runs
