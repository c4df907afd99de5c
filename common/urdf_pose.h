// A URDF <origin> (urdfdom's urdf::Pose) as an Eigen transform: the one conversion, for the modules that
// read URDFs with urdfdom (sim's robot model, control's kinematics). Header-only: it needs urdfdom's
// headers, which those modules bring; vsgrasp_common itself stays on Eigen only.
#pragma once

#include <urdf_model/pose.h>

#include <Eigen/Geometry>

namespace vsgrasp {

/// parent_T_child of a URDF pose: the rotation from its quaternion (normalised), then its position.
inline Eigen::Isometry3d urdf_pose_to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

}  // namespace vsgrasp
