#include "control/top_down_ik.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vsgrasp::control {
namespace {

constexpr double kTol = 1e-9;

std::string deg(double rad) { return std::to_string(rad * 180.0 / std::numbers::pi) + " deg"; }

}  // namespace

std::string to_string(IkStatus s) { return to_name(kIkStatusNames, s); }

TopDownIk::TopDownIk(const ArmKinematics& arm) : lower_(arm.lower_rad()), upper_(arm.upper_rad()) {
  // zero-pose origins of J2..J5 and the TCP, in the base frame
  const auto& j = arm.joints();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  Eigen::Vector3d p[kNumArmJoints], z[kNumArmJoints];
  for (int i = 0; i < kNumArmJoints; ++i) {
    t = t * j[i].parent_T_joint;
    p[i] = t.translation();
    z[i] = t.linear() * j[i].axis;
  }
  const Eigen::Vector3d tcp = arm.base_T_tcp(Vector5d::Zero()).translation();
  const Eigen::Vector3d hand_x = arm.base_T_hand(Vector5d::Zero()).linear().col(0);
  auto require = [&](bool ok, const std::string& what) {
    if (!ok)
      throw KinematicsError(arm.source() + ": top-down IK needs the Movemaster structure of assets/rvm2 (" +
                            what + ")");
  };
  require((z[0] - Eigen::Vector3d::UnitZ()).norm() < kTol && p[0].head<2>().norm() < kTol,
          "J1 axis vertical through the base origin");
  for (int i = 1; i <= 3; ++i)
    require((z[i] + Eigen::Vector3d::UnitY()).norm() < kTol, "J2..J4 axes along -y");
  require(
      (z[4] - Eigen::Vector3d::UnitX()).norm() < kTol && (hand_x - Eigen::Vector3d::UnitX()).norm() < kTol,
      "J5 axis and hand x along +x at zero");
  for (const Eigen::Vector3d& q : {p[2], p[3], p[4], tcp})
    require(std::abs(q.y()) < kTol && std::abs(q.z() - p[1].z()) < kTol && std::abs(p[1].y()) < kTol,
            "J2..J5 and the TCP on one horizontal line at zero");
  d1_ = p[1].z();
  a1_ = p[1].x();
  a2_ = p[2].x() - p[1].x();
  a3_ = p[3].x() - p[2].x();
  l_ = tcp.x() - p[3].x();
  require(a2_ > 0 && a3_ > 0 && l_ > 0, "positive link lengths");
}

IkResult TopDownIk::solve(const Eigen::Vector3d& pos, double jaw_yaw, double current_q5,
                          double symmetry) const {
  if (!pos.allFinite() || !std::isfinite(jaw_yaw) || !std::isfinite(current_q5) || !(symmetry > 0.0))
    throw std::invalid_argument("TopDownIk::solve: non-finite position/yaw/current J5 or symmetry <= 0");
  IkResult out;
  const double r = std::hypot(pos.x(), pos.y());
  if (r < 1e-6) {
    out.message = "TCP target on the J1 axis (waist angle undefined)";
    return out;
  }
  Vector5d q;
  q(0) = std::atan2(pos.y(), pos.x());
  // wrist-pitch axis L above the TCP; two-link problem about the shoulder
  const double rho = r - a1_, h = pos.z() + l_ - d1_;
  const double c3 = (rho * rho + h * h - a2_ * a2_ - a3_ * a3_) / (2.0 * a2_ * a3_);
  if (c3 > 1.0 + 1e-12 || c3 < -1.0 - 1e-12) {
    out.message = "wrist point " + std::to_string(std::hypot(rho, h)) + " m from the shoulder, reach is " +
                  std::to_string(std::abs(a2_ - a3_)) + ".." + std::to_string(a2_ + a3_) + " m";
    return out;
  }
  q(2) = -std::acos(std::clamp(c3, -1.0, 1.0));  // elbow up
  q(1) = std::atan2(h, rho) - std::atan2(a3_ * std::sin(q(2)), a2_ + a3_ * std::cos(q(2)));
  q(3) = -std::numbers::pi / 2 - q(1) - q(2);
  // J5: the symmetric solution within range closest to the current J5
  const double base5 = q(0) + std::numbers::pi / 2 - jaw_yaw;
  const double k_lo = std::ceil((lower_(4) - base5) / symmetry - 1e-12);
  const double k_hi = std::floor((upper_(4) - base5) / symmetry + 1e-12);
  if (k_lo > k_hi) {
    q(4) = base5;
  } else {
    const double k = std::clamp(std::round((current_q5 - base5) / symmetry), k_lo, k_hi);
    q(4) = std::clamp(base5 + k * symmetry, lower_(4), upper_(4));
  }
  out.q_rad = q;
  for (int i = 0; i < kNumArmJoints; ++i) {
    if (q(i) < lower_(i) - 1e-12 || q(i) > upper_(i) + 1e-12) {
      out.status = IkStatus::kJointLimit;
      out.message = std::string(ArmKinematics::kJointNames[i]) + " = " + deg(q(i)) + " outside " +
                    deg(lower_(i)) + ".." + deg(upper_(i));
      return out;
    }
  }
  out.status = IkStatus::kOk;
  return out;
}

}  // namespace vsgrasp::control
