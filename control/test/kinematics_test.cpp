// ArmKinematics: URDF loading and errors, FK against an independent closed-form Movemaster FK (docs/design.md
// section 4), Jacobians against finite differences of the FK, hand-eye and twist transforms.
#include <gtest/gtest.h>

#include <fstream>
#include <random>

#include "control/arm_kinematics.h"
#include "test_scene.h"

namespace vsgrasp::control {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Vector5d random_q(std::mt19937_64& rng, const ArmKinematics& a) {
  Vector5d q;
  for (int i = 0; i < kNumArmJoints; ++i)
    q(i) = std::uniform_real_distribution<double>(a.lower_rad()(i), a.upper_rad()(i))(rng);
  return q;
}

// rotation vector of R (log map), |angle| < pi
Eigen::Vector3d log_so3(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
    s.replace(p, from.size(), to);
  return s;
}

TEST(ArmKinematics, JointRangesAndSpeedsAreTable1) {
  const ArmKinematics& a = test::arm();
  const double lo[] = {-150, -30, -120, -200, -180}, hi[] = {150, 100, 0, 20, 180},
               speed[] = {140, 79, 140, 163, 223};
  for (int i = 0; i < kNumArmJoints; ++i) {
    EXPECT_EQ(a.joints()[i].name, ArmKinematics::kJointNames[i]);
    EXPECT_NEAR(a.lower_rad()(i), lo[i] * kDeg, 1e-9) << i;
    EXPECT_NEAR(a.upper_rad()(i), hi[i] * kDeg, 1e-9) << i;
    EXPECT_NEAR(a.max_speed_radps()(i), speed[i] * kDeg, 1e-9) << i;
  }
  EXPECT_TRUE(a.within_limits(Vector5d::Zero()));
  EXPECT_FALSE(a.within_limits((Vector5d() << 0, 0, 0.1, 0, 0).finished()));
}

// Independent closed-form FK in the Movemaster convention (docs/design.md §4), written here from the
// published dimensions: d1 = 0.400, a1 = 0.120, a2 = 0.250, a3 = 0.200, wrist -> flange 0.070 m; the TCP is
// 0.170 m beyond the flange on the hand axis (URDF tcp_joint), the camera 0.030 m along it and 0.060 m off.
TEST(ArmKinematics, FkMatchesClosedFormMovemasterFk) {
  const double d1 = 0.400, a1 = 0.120, a2 = 0.250, a3 = 0.200, flange = 0.070, tcp = 0.170;
  std::mt19937_64 rng(1);
  const ArmKinematics& a = test::arm();
  for (int n = 0; n < 500; ++n) {
    const Vector5d q = random_q(rng, a);
    const double t1 = q(0), t2 = q(1), t23 = q(1) + q(2), t234 = q(1) + q(2) + q(3), t5 = q(4);
    const double l = flange + tcp;
    const double r = a1 + a2 * std::cos(t2) + a3 * std::cos(t23) + l * std::cos(t234);
    const Eigen::Vector3d p(r * std::cos(t1), r * std::sin(t1),
                            d1 + a2 * std::sin(t2) + a3 * std::sin(t23) + l * std::sin(t234));
    // hand orientation: waist yaw, then pitch up by theta234 (rotation about -y), then roll about the hand x
    const Eigen::Matrix3d rot =
        (Eigen::AngleAxisd(t1, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(-t234, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(t5, Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
    const Eigen::Isometry3d fk = a.base_T_tcp(q);
    EXPECT_LT((fk.translation() - p).norm(), 1e-9) << q.transpose();
    EXPECT_LT((fk.linear() - rot).norm(), 1e-9) << q.transpose();
    // camera: 0.100 m along the hand axis from the flange, 0.070 m along hand z; optical z tilted 35 deg
    // from the hand axis toward it (cos35 x_hand - sin35 z_hand), optical x = hand y (image right = jaw
    // direction), optical y = optical z x optical x
    const double tilt = 35.0 * std::numbers::pi / 180.0;
    const Eigen::Vector3d flange_p = p - tcp * rot.col(0);
    const Eigen::Isometry3d cam = a.base_T_camera(q);
    const Eigen::Vector3d oz = std::cos(tilt) * rot.col(0) - std::sin(tilt) * rot.col(2);
    EXPECT_LT((cam.translation() - (flange_p + 0.100 * rot.col(0) + 0.070 * rot.col(2))).norm(), 1e-9);
    EXPECT_LT((cam.linear().col(2) - oz).norm(), 1e-9);
    EXPECT_LT((cam.linear().col(0) - rot.col(1)).norm(), 1e-9);
    EXPECT_LT((cam.linear().col(1) - oz.cross(rot.col(1))).norm(), 1e-9);
  }
}

// Analytic 6x5 Jacobians vs central finite differences of the FK (linear: translation; angular: log of
// R(q + h) R(q - h)^T / 2h).
TEST(ArmKinematics, JacobiansMatchFiniteDifferencesOfFk) {
  std::mt19937_64 rng(2);
  const ArmKinematics& a = test::arm();
  const double h = 1e-6;
  for (int n = 0; n < 200; ++n) {
    const Vector5d q = random_q(rng, a);
    for (int frame = 0; frame < 2; ++frame) {
      auto fk = [&](const Vector5d& x) { return frame == 0 ? a.base_T_tcp(x) : a.base_T_camera(x); };
      const Jacobian6x5 j = frame == 0 ? a.jacobian_tcp(q) : a.jacobian_camera(q);
      Jacobian6x5 fd;
      for (int i = 0; i < kNumArmJoints; ++i) {
        Vector5d qp = q, qm = q;
        qp(i) += h;
        qm(i) -= h;
        const Eigen::Isometry3d tp = fk(qp), tm = fk(qm);
        fd.block<3, 1>(0, i) = (tp.translation() - tm.translation()) / (2 * h);
        fd.block<3, 1>(3, i) = log_so3(tp.linear() * tm.linear().transpose()) / (2 * h);
      }
      EXPECT_LT((j - fd).cwiseAbs().maxCoeff(), 1e-5) << (frame == 0 ? "tcp" : "camera") << "\n" << j - fd;
    }
  }
}

// cVe eJe (ViSP's chain) equals the camera Jacobian expressed in the camera frame, and the camera's twist
// in its own frame matches finite differences of its pose.
TEST(ArmKinematics, TwistTransformChainsToTheCameraJacobian) {
  std::mt19937_64 rng(3);
  const ArmKinematics& a = test::arm();
  const Matrix6d cve = a.cVe();
  const double h = 1e-6;
  for (int n = 0; n < 100; ++n) {
    const Vector5d q = random_q(rng, a);
    const Jacobian6x5 cjc = a.camera_jacobian_in_camera(q);
    EXPECT_LT((cve * a.ee_jacobian_in_ee(q) - cjc).cwiseAbs().maxCoeff(), 1e-12);
    for (int i = 0; i < kNumArmJoints; ++i) {
      Vector5d qp = q, qm = q;
      qp(i) += h;
      qm(i) -= h;
      // relative motion of the camera frame expressed in the camera frame: c_T_c' = c_T_w w_T_c'
      const Eigen::Isometry3d c0 = a.base_T_camera(q);
      const Eigen::Isometry3d dp = c0.inverse() * a.base_T_camera(qp),
                              dm = c0.inverse() * a.base_T_camera(qm);
      const Eigen::Vector3d v = (dp.translation() - dm.translation()) / (2 * h);
      const Eigen::Vector3d w = log_so3(dp.linear() * dm.linear().transpose()) / (2 * h);
      EXPECT_LT((cjc.block<3, 1>(0, i) - v).norm(), 1e-6);
      EXPECT_LT((cjc.block<3, 1>(3, i) - w).norm(), 1e-6);
    }
  }
  // hand-eye: the URDF's camera_joint (0.10, 0, 0.07) from the flange, TCP 0.17 along the hand axis
  EXPECT_LT((a.hand_T_camera().translation() - Eigen::Vector3d(0.10, 0, 0.07)).norm(), 1e-12);
  EXPECT_LT((a.tcp_T_camera().translation() - Eigen::Vector3d(-0.07, 0, 0.07)).norm(), 1e-12);
}

TEST(ArmKinematics, BadUrdfErrorsNameTheFileAndItem) {
  auto message_of = [](auto&& f) {
    try {
      f();
    } catch (const KinematicsError& e) {
      return std::string(e.what());
    }
    return std::string("no KinematicsError");
  };
  const std::string missing = "/nonexistent/rvm2.urdf";
  EXPECT_NE(message_of([&] { ArmKinematics::from_urdf_file(missing); }).find(missing), std::string::npos);
  EXPECT_NE(message_of([&] { ArmKinematics::from_urdf_string("<robot", "bad.urdf"); }).find("bad.urdf"),
            std::string::npos);
  const std::string xml = read_file(ArmKinematics::default_urdf_path());
  ASSERT_FALSE(xml.empty());
  const std::string no_elbow = message_of([&] {
    ArmKinematics::from_urdf_string(replace_all(xml, "joint3_elbow", "joint3_renamed"), "no_elbow.urdf");
  });
  EXPECT_NE(no_elbow.find("joint3_elbow"), std::string::npos) << no_elbow;
  EXPECT_NE(no_elbow.find("no_elbow.urdf"), std::string::npos) << no_elbow;
  const std::string no_camera = message_of([&] {
    ArmKinematics::from_urdf_string(replace_all(xml, "camera_optical", "camera_renamed"), "no_cam.urdf");
  });
  EXPECT_NE(no_camera.find("camera_optical"), std::string::npos) << no_camera;
  const std::string prismatic = message_of([&] {
    ArmKinematics::from_urdf_string(replace_all(xml, "<joint name=\"joint2_shoulder\" type=\"revolute\">",
                                                "<joint name=\"joint2_shoulder\" type=\"prismatic\">"),
                                    "prismatic.urdf");
  });
  EXPECT_NE(prismatic.find("joint2_shoulder"), std::string::npos) << prismatic;
}

}  // namespace
}  // namespace vsgrasp::control
