// Test helpers: the RV-M2's kinematics written independently of the URDF loader and of Bullet, from the
// Movemaster formula of docs/design.md §4 (pitch angles from horizontal, theta234 = theta2+theta3+theta4):
//   r = a1 + a2 cos t2 + a3 cos t23 + L cos t234,  x = r cos t1,  y = r sin t1,
//   z = d1 + a2 sin t2 + a3 sin t23 + L sin t234,
// with the hand orientation Rz(t1) Ry(-t234) Rx(t5) (zero pose: hand along +x, jaws along y).
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace vsgrasp::sim::test {

inline constexpr double kD1 = 0.300 + 0.100;   // base -> J1 joint -> J2 axis height [m]
inline constexpr double kA1 = 0.120;           // J1 axis -> J2 axis
inline constexpr double kA2 = 0.250;           // upper arm
inline constexpr double kA3 = 0.200;           // forearm
inline constexpr double kTcp = 0.070 + 0.170;  // J4 axis -> flange -> tcp, along the hand axis

inline double deg(double d) { return d * M_PI / 180.0; }

/// world_T_tcp for q = (t1..t5) [rad].
inline Eigen::Isometry3d analytic_tcp(const Eigen::VectorXd& q) {
  const double t1 = q[0], t2 = q[1], t23 = q[1] + q[2], t234 = q[1] + q[2] + q[3];
  const double r = kA1 + kA2 * std::cos(t2) + kA3 * std::cos(t23) + kTcp * std::cos(t234);
  const double z = kD1 + kA2 * std::sin(t2) + kA3 * std::sin(t23) + kTcp * std::sin(t234);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << r * std::cos(t1), r * std::sin(t1), z;
  t.linear() =
      (Eigen::AngleAxisd(t1, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-t234, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(q[4], Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return t;
}

/// Top-down IK (hand pointing straight down, theta234 = -90 deg, elbow up): joint angles that put the TCP
/// at p with the jaws along world y turned by yaw about z (the jaw direction is at 90 deg + t1 - t5 from
/// +x, so t5 = t1 - yaw). Returns false if out of reach.
inline bool top_down_ik(const Eigen::Vector3d& p, double yaw, Eigen::VectorXd& q) {
  const double t1 = std::atan2(p.y(), p.x());
  const double r = std::hypot(p.x(), p.y());
  // wrist pitch axis (J4) is kTcp above the TCP
  const double u = r - kA1, w = p.z() + kTcp - kD1;
  const double c3 = (u * u + w * w - kA2 * kA2 - kA3 * kA3) / (2 * kA2 * kA3);
  if (std::abs(c3) > 1) return false;
  const double t3 = -std::acos(c3);  // elbow up: theta3 <= 0
  const double t2 = std::atan2(w, u) - std::atan2(kA3 * std::sin(t3), kA2 + kA3 * std::cos(t3));
  q.resize(5);
  q << t1, t2, t3, -M_PI / 2 - t2 - t3, t1 - yaw;
  return true;
}

}  // namespace vsgrasp::sim::test
