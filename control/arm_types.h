// Small shared types of the 5-DOF arm: joint vectors, Jacobians, the kinematics error.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include "common/arm_joint_count.h"
#include "common/user_input_error.h"

namespace vsgrasp::control {

/// Number of arm joints (J1 waist .. J5 wrist roll); the gripper jaws are not part of the arm.
inline constexpr int kNumArmJoints = vsgrasp::kNumArmJoints;  // common/arm_joint_count.h

using Vector5d = Eigen::Matrix<double, kNumArmJoints, 1>;
/// Geometric Jacobian, rows [v (3, m/s); omega (3, rad/s)], columns the 5 joints (rad/s).
using Jacobian6x5 = Eigen::Matrix<double, 6, kNumArmJoints>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// A bad or unsuitable URDF (missing file, joint or frame, wrong joint type). The message names the file
/// and the item.
class KinematicsError : public std::runtime_error, public UserInputError {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vsgrasp::control
