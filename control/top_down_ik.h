// Analytic inverse kinematics of the RV-M2 for the top-down hand pose of the pre-grasp and the oracle:
// the hand points straight down (theta2 + theta3 + theta4 = -90 deg), the TCP at a given position, the jaws
// at a given yaw about the vertical (modulo the object's symmetry, 90 deg for the cube).
#pragma once

#include <Eigen/Core>
#include <numbers>
#include <string>

#include "common/enum_names.h"
#include "control/arm_kinematics.h"

namespace vsgrasp::control {

enum class IkStatus {
  kOk,
  kUnreachable,  // the wrist point is out of the arm's reach (or on the J1 axis)
  kJointLimit,   // the elbow-up solution exists but a joint is outside its range
};

inline constexpr EnumNames<IkStatus, 3> kIkStatusNames{"IK status",
                                                       {{{IkStatus::kOk, "ok"},
                                                         {IkStatus::kUnreachable, "unreachable"},
                                                         {IkStatus::kJointLimit, "joint_limit"}}}};

std::string to_string(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::kUnreachable;
  Vector5d q_rad = Vector5d::Zero();  // valid when ok(); for kJointLimit the out-of-range solution
  std::string message;                // why not ok, with the joint/value
  bool ok() const { return status == IkStatus::kOk; }
};

/// Closed-form IK in the Movemaster convention (docs/design.md §4). With theta234 = -pi/2 the wrist-pitch
/// axis sits L = |J4 -> TCP| straight above the TCP; then, in the arm plane (r, z) about the shoulder,
///   theta1 = atan2(y, x),  rho = r - a1,  h = z + L - d1,
///   cos theta3 = (rho^2 + h^2 - a2^2 - a3^2) / (2 a2 a3),  theta3 = -acos(.) (elbow up, theta3 <= 0),
///   theta2 = atan2(h, rho) - atan2(a3 sin theta3, a2 + a3 cos theta3),  theta4 = -pi/2 - theta2 - theta3,
/// and the jaw direction (hand y axis) has yaw psi = theta1 + pi/2 - theta5 about world z, so
///   theta5 = theta1 + pi/2 - psi + k * symmetry, k chosen within J5's range and closest to the current J5.
/// Only the "front" solution (TCP on the +r side of J1) is returned.
class TopDownIk {
 public:
  /// Reads a1, d1, a2, a3, L from the arm's zero pose. Throws KinematicsError if the arm is not of the
  /// assumed structure (J1 vertical through the origin, J2..J4 parallel along -y, links along x at zero,
  /// J5 along the hand's x, TCP on the J5 axis).
  explicit TopDownIk(const ArmKinematics& arm);

  /// tcp_position_m: TCP target in the base frame (m). jaw_yaw_rad: wanted yaw of the jaw direction (the
  /// hand's y axis) about world z. current_q5_rad: for choosing among the symmetric J5 solutions.
  /// symmetry_rad: the object's rotational symmetry (pi/2 for a square top face, pi for a plain parallel
  /// grasp); must be > 0. Expected outcomes are statuses; a non-finite argument throws std::invalid_argument.
  IkResult solve(const Eigen::Vector3d& tcp_position_m, double jaw_yaw_rad, double current_q5_rad = 0.0,
                 double symmetry_rad = std::numbers::pi / 2) const;

  /// Jaw yaw psi = theta1 + pi/2 - theta5 of a top-down configuration.
  static double jaw_yaw_rad(const Vector5d& q_rad) { return q_rad(0) + std::numbers::pi / 2 - q_rad(4); }

  double d1_m() const { return d1_; }  // base plane -> J2 axis
  double a1_m() const { return a1_; }  // J1 axis -> J2 axis
  double a2_m() const { return a2_; }  // upper arm
  double a3_m() const { return a3_; }  // forearm
  double l_m() const { return l_; }    // J4 axis -> TCP

 private:
  Vector5d lower_, upper_;
  double d1_ = 0, a1_ = 0, a2_ = 0, a3_ = 0, l_ = 0;
};

}  // namespace vsgrasp::control
