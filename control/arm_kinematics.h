// RV-M2 arm kinematics from the URDF model (assets/rvm2/rvm2.urdf), independent of the simulator: forward
// kinematics of the TCP and the eye-in-hand camera, their 6x5 geometric Jacobians, the hand-eye transform
// and the twist transform cVe used by the image-Jacobian servo (docs/design.md §4 and §9).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

#include "control/arm_types.h"

namespace vsgrasp::control {

/// One revolute arm joint as the URDF gives it.
struct ArmJoint {
  std::string name;
  Eigen::Isometry3d parent_T_joint = Eigen::Isometry3d::Identity();  // joint origin in the parent link
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                   // unit axis in the joint frame
  double lower_rad = 0, upper_rad = 0;
  double max_speed_radps = 0;  // URDF <limit velocity>: the paper's Table 1
};

/// Kinematic chain base_link -> joint1_waist .. joint5_wrist_roll -> hand_link, with the fixed frames
/// `tcp` and `camera_optical` on the hand. The base frame is the world frame (robot base at the origin).
/// Frame names: "base" = world, "hand" = hand_link (the flange; J5's child), "tcp", "camera" =
/// camera_optical (x right, y down, z forward). q: 5 joint angles, rad, in the URDF/Table 1 convention.
class ArmKinematics {
 public:
  static constexpr const char* kJointNames[kNumArmJoints] = {
      "joint1_waist", "joint2_shoulder", "joint3_elbow", "joint4_wrist_pitch", "joint5_wrist_roll"};
  static constexpr const char* kBaseLink = "base_link";
  static constexpr const char* kHandLink = "hand_link";
  static constexpr const char* kTcpFrame = "tcp";
  static constexpr const char* kCameraFrame = "camera_optical";

  /// Reads the chain from a URDF file. Throws KinematicsError naming the file and the missing/invalid item
  /// (file unreadable or unparsable; a joint of kJointNames missing, not revolute, or not in one chain
  /// from kBaseLink; tcp/camera frame missing or not rigidly fixed to the hand link).
  static ArmKinematics from_urdf_file(const std::string& path);
  /// Same from URDF text; source_name is used in error messages.
  static ArmKinematics from_urdf_string(const std::string& xml, const std::string& source_name = "<string>");
  /// The project's model: VSGRASP_ASSETS_DIR "/rvm2/rvm2.urdf".
  static ArmKinematics rvm2();
  static std::string default_urdf_path();

  const std::array<ArmJoint, kNumArmJoints>& joints() const { return joints_; }
  Vector5d lower_rad() const;
  Vector5d upper_rad() const;
  Vector5d max_speed_radps() const;
  /// True when lower - tol <= q <= upper + tol for every joint.
  bool within_limits(const Vector5d& q_rad, double tol_rad = 0.0) const;

  /// Forward kinematics (world frame = base frame).
  Eigen::Isometry3d base_T_hand(const Vector5d& q_rad) const;
  Eigen::Isometry3d base_T_tcp(const Vector5d& q_rad) const;
  Eigen::Isometry3d base_T_camera(const Vector5d& q_rad) const;

  /// Geometric Jacobians (6x5), base frame: rows [v of the frame's origin (m/s); omega (rad/s)].
  Jacobian6x5 jacobian_tcp(const Vector5d& q_rad) const;
  Jacobian6x5 jacobian_camera(const Vector5d& q_rad) const;
  /// eJe: the TCP Jacobian expressed in the TCP frame ("e" = end effector = tcp, ViSP's naming).
  Jacobian6x5 ee_jacobian_in_ee(const Vector5d& q_rad) const;
  /// cJc = cVe eJe: the camera Jacobian expressed in the camera frame (what the interaction matrix needs).
  Jacobian6x5 camera_jacobian_in_camera(const Vector5d& q_rad) const;

  /// Hand-eye transforms (constant).
  const Eigen::Isometry3d& hand_T_tcp() const { return hand_T_tcp_; }
  const Eigen::Isometry3d& hand_T_camera() const { return hand_T_camera_; }
  Eigen::Isometry3d tcp_T_camera() const { return hand_T_tcp_.inverse() * hand_T_camera_; }
  /// cVe (6x6): maps a twist [v; omega] of the TCP frame, expressed in the TCP frame, to the camera frame's
  /// twist in the camera frame: with c_T_e = (R, t), cVe = [R, [t]x R; 0, R].
  Matrix6d cVe() const;

  const std::string& source() const { return source_; }

 private:
  ArmKinematics() = default;
  // frames after each joint's rotation; p_i, z_i for the Jacobian
  void chain(const Vector5d& q, std::array<Eigen::Vector3d, kNumArmJoints>* origins,
             std::array<Eigen::Vector3d, kNumArmJoints>* axes, Eigen::Isometry3d* base_T_hand) const;
  Jacobian6x5 jacobian_of(const Vector5d& q, const Eigen::Isometry3d& hand_T_frame) const;

  std::string source_;
  std::array<ArmJoint, kNumArmJoints> joints_;
  Eigen::Isometry3d hand_T_tcp_ = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d hand_T_camera_ = Eigen::Isometry3d::Identity();
};

/// Skew-symmetric matrix [v]x with [v]x w = v x w.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

/// Twist transform bVa (6x6) for b_T_a = (R, t): [v_b; w_b] = bVa [v_a; w_a] (twists of the same rigid
/// motion, reference point moved from a's origin to b's, expressed in b): [R, [t]x R; 0, R].
Matrix6d twist_transform(const Eigen::Isometry3d& b_T_a);

}  // namespace vsgrasp::control
