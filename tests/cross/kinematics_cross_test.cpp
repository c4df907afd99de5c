// Two independent formulations of the RV-M2's kinematics against each other: control::ArmKinematics
// (urdfdom, no Bullet) and the Bullet multibody of sim::World built from the same URDF. FK of the TCP and
// the camera optical frame must agree, and the analytic 6x5 TCP Jacobian must equal central finite
// differences of the Bullet TCP pose (Pinocchio-style cross-checks, docs/architecture.md "Conventions").
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "control/arm_kinematics.h"
#include "sim/world.h"

namespace vsgrasp {
namespace {

/// A seeded configuration inside the joint ranges, `margin_rad` away from each limit.
control::Vector5d random_q(std::mt19937_64& rng, const control::ArmKinematics& arm, double margin_rad) {
  control::Vector5d q;
  for (int i = 0; i < control::kNumArmJoints; ++i) {
    q(i) = std::uniform_real_distribution<double>(arm.lower_rad()(i) + margin_rad,
                                                  arm.upper_rad()(i) - margin_rad)(rng);
  }
  return q;
}

/// Rotation angle of a^T b [rad].
double rotation_error(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

/// log of a rotation matrix as a rotation vector (axis * angle) [rad].
Eigen::Vector3d log_so3(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.axis() * aa.angle();
}

TEST(CrossKinematics, ArmKinematicsFkEqualsBulletFramesOver100RandomConfigurations) {
  const control::ArmKinematics arm = control::ArmKinematics::rvm2();
  sim::World world;
  ASSERT_EQ(world.arm_joint_names().size(), 5u);
  for (int i = 0; i < 5; ++i) {
    ASSERT_EQ(world.arm_joint_names()[static_cast<size_t>(i)], control::ArmKinematics::kJointNames[i]);
  }
  std::mt19937_64 rng(0x5eed0001);
  double worst_tcp_m = 0, worst_tcp_rad = 0, worst_cam_m = 0, worst_cam_rad = 0;
  for (int n = 0; n < 100; ++n) {
    const control::Vector5d q = random_q(rng, arm, 0.0);
    world.set_joint_positions(q);
    ASSERT_LT((world.joint_positions() - q).norm(), 1e-12)
        << "set_joint_positions clamped q = " << q.transpose();
    const Eigen::Isometry3d bt = world.frame_pose("tcp"), at = arm.base_T_tcp(q);
    const Eigen::Isometry3d bc = world.frame_pose("camera_optical"), ac = arm.base_T_camera(q);
    const double tcp_m = (bt.translation() - at.translation()).norm();
    const double tcp_rad = rotation_error(bt.linear(), at.linear());
    const double cam_m = (bc.translation() - ac.translation()).norm();
    const double cam_rad = rotation_error(bc.linear(), ac.linear());
    EXPECT_LT(tcp_m, 1e-6) << "TCP position, configuration " << n << ", q = " << q.transpose();
    EXPECT_LT(tcp_rad, 1e-6) << "TCP orientation, configuration " << n << ", q = " << q.transpose();
    EXPECT_LT(cam_m, 1e-6) << "camera position, configuration " << n << ", q = " << q.transpose();
    EXPECT_LT(cam_rad, 1e-6) << "camera orientation, configuration " << n << ", q = " << q.transpose();
    worst_tcp_m = std::max(worst_tcp_m, tcp_m);
    worst_tcp_rad = std::max(worst_tcp_rad, tcp_rad);
    worst_cam_m = std::max(worst_cam_m, cam_m);
    worst_cam_rad = std::max(worst_cam_rad, cam_rad);
  }
  RecordProperty("worst_tcp_m", std::to_string(worst_tcp_m));
  RecordProperty("worst_camera_m", std::to_string(worst_cam_m));
  std::printf("worst FK disagreement over 100 q: tcp %.3g m %.3g rad, camera %.3g m %.3g rad\n", worst_tcp_m,
              worst_tcp_rad, worst_cam_m, worst_cam_rad);
}

TEST(CrossKinematics, TcpJacobianEqualsFiniteDifferencesOfBulletPose) {
  const control::ArmKinematics arm = control::ArmKinematics::rvm2();
  sim::World world;
  std::mt19937_64 rng(0x5eed0002);
  constexpr double kStep = 1e-5;  // central differences: truncation ~h^2, rounding ~1e-16/h, both << 1e-5
  double worst = 0;
  for (int n = 0; n < 30; ++n) {
    const control::Vector5d q = random_q(rng, arm, 2 * kStep);
    control::Jacobian6x5 fd;
    for (int j = 0; j < 5; ++j) {
      control::Vector5d qp = q, qm = q;
      qp(j) += kStep;
      qm(j) -= kStep;
      world.set_joint_positions(qp);
      const Eigen::Isometry3d tp = world.frame_pose("tcp");
      world.set_joint_positions(qm);
      const Eigen::Isometry3d tm = world.frame_pose("tcp");
      fd.block<3, 1>(0, j) = (tp.translation() - tm.translation()) / (2 * kStep);
      // R(q + h e_j) ~ exp([w]x 2h) R(q - h e_j) with w the base-frame angular velocity: w = log(R+ R-^T) /
      // 2h
      fd.block<3, 1>(3, j) = log_so3(tp.linear() * tm.linear().transpose()) / (2 * kStep);
    }
    const control::Jacobian6x5 analytic = arm.jacobian_tcp(q);
    const double err = (analytic - fd).cwiseAbs().maxCoeff();
    EXPECT_LT(err, 1e-5) << "configuration " << n << ", q = " << q.transpose() << "\nanalytic:\n"
                         << analytic << "\nfinite differences of Bullet:\n"
                         << fd;
    worst = std::max(worst, err);
  }
  std::printf("worst |J_analytic - J_fd(Bullet)| over 30 q: %.3g\n", worst);
}

}  // namespace
}  // namespace vsgrasp
