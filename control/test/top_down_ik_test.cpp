// Top-down IK: FK(IK(x)) = x over the workspace, the jaw yaw, J5's choice, unreachable and joint-limit cases;
// the pre-grasp reference features s* against projecting the cube from the arm's pre-grasp pose.
#include <gtest/gtest.h>

#include <random>

#include "control/pregrasp.h"
#include "control/top_down_ik.h"
#include "test_scene.h"

namespace vsgrasp::control {
namespace {

constexpr double kPi = std::numbers::pi;

// a - b wrapped into (-period/2, period/2]
double wrap(double a, double period) { return a - period * std::round(a / period); }

TEST(TopDownIk, ReadsTheDesignDimensionsFromTheUrdf) {
  const TopDownIk ik(test::arm());
  EXPECT_NEAR(ik.d1_m(), 0.400, 1e-12);
  EXPECT_NEAR(ik.a1_m(), 0.120, 1e-12);
  EXPECT_NEAR(ik.a2_m(), 0.250, 1e-12);
  EXPECT_NEAR(ik.a3_m(), 0.200, 1e-12);
  EXPECT_NEAR(ik.l_m(), 0.070 + 0.170, 1e-12);
}

TEST(TopDownIk, ForwardOfInverseIsTheTargetOverTheWorkspace) {
  const ArmKinematics& a = test::arm();
  const TopDownIk ik(a);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> radius(0.25, 0.65), azimuth(-140 * kPi / 180, 140 * kPi / 180),
      height(0.0, 0.35), yaw(-kPi, kPi), q5(-kPi, kPi);
  int ok = 0, n = 2000;
  for (int i = 0; i < n; ++i) {
    const double r = radius(rng), az = azimuth(rng);
    const Eigen::Vector3d target(r * std::cos(az), r * std::sin(az), height(rng));
    const double psi = yaw(rng), current = q5(rng);
    const IkResult res = ik.solve(target, psi, current);
    if (!res.ok()) {
      EXPECT_FALSE(res.message.empty());
      continue;
    }
    ++ok;
    const Eigen::Isometry3d fk = a.base_T_tcp(res.q_rad);
    EXPECT_LT((fk.translation() - target).norm(), 1e-9) << target.transpose();
    EXPECT_LT((fk.linear().col(0) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-9);  // hand straight down
    EXPECT_NEAR(res.q_rad(1) + res.q_rad(2) + res.q_rad(3), -kPi / 2, 1e-12);
    EXPECT_LE(res.q_rad(2), 0.0);  // elbow up
    EXPECT_TRUE(a.within_limits(res.q_rad, 1e-12));
    // jaws (hand y) at the requested yaw modulo 90 deg
    const Eigen::Vector3d jaw = fk.linear().col(1);
    EXPECT_NEAR(wrap(std::atan2(jaw.y(), jaw.x()) - psi, kPi / 2), 0.0, 1e-9);
    EXPECT_NEAR(wrap(TopDownIk::jaw_yaw_rad(res.q_rad) - psi, kPi / 2), 0.0, 1e-12);
    // J5: no other in-range solution (J5 + k pi/2) is closer to the current J5
    for (int k = -4; k <= 4; ++k) {
      const double alt = res.q_rad(4) + k * kPi / 2;
      if (k == 0 || alt < a.lower_rad()(4) || alt > a.upper_rad()(4)) continue;
      EXPECT_LE(std::abs(res.q_rad(4) - current), std::abs(alt - current) + 1e-12);
    }
  }
  EXPECT_GT(ok, n / 2);  // most of this box is reachable top-down
}

TEST(TopDownIk, UnreachableAndJointLimitAreStatuses) {
  const TopDownIk ik(test::arm());
  const IkResult far = ik.solve({1.5, 0.0, 0.1}, 0.0);
  EXPECT_EQ(far.status, IkStatus::kUnreachable);
  EXPECT_NE(far.message.find("reach"), std::string::npos) << far.message;
  EXPECT_EQ(ik.solve({0.0, 0.0, 0.1}, 0.0).status, IkStatus::kUnreachable);  // on the J1 axis
  const IkResult behind = ik.solve({-0.45, 0.05, 0.1}, 0.0);                 // waist at ~174 deg
  EXPECT_EQ(behind.status, IkStatus::kJointLimit);
  EXPECT_NE(behind.message.find("joint1_waist"), std::string::npos) << behind.message;
  EXPECT_THROW(ik.solve({std::nan(""), 0, 0}, 0.0), std::invalid_argument);
}

// s* from the cube size, intrinsics and hand-eye transform equals the projection of the cube's top corners
// from the camera pose FK(IK(pre-grasp)) of the arm, for cubes anywhere in the start band and at any yaw.
TEST(PreGrasp, ReferenceFeaturesEqualProjectionFromTheArmsPreGraspPose) {
  const ArmKinematics& a = test::arm();
  const TopDownIk ik(a);
  const render::Intrinsics k = test::camera_640x480();
  const CubeModel cube;
  const double h = 0.10;
  const ReferenceFeatures ref = reference_features(a, k, cube, h);
  // camera 0.07 m behind the TCP along the approach axis, its axis 35 deg off the vertical
  EXPECT_NEAR(ref.depth_m, (h + 0.07) / std::cos(35.0 * kPi / 180.0), 1e-12);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> radius(0.44, 0.50), azimuth(-0.6, 0.6), yaw(-kPi, kPi);
  for (int n = 0; n < 200; ++n) {
    const double r = radius(rng), az = azimuth(rng), psi = yaw(rng);
    const Eigen::Vector3d top(r * std::cos(az), r * std::sin(az), 0.03);
    const IkResult res = pregrasp_ik(ik, cube, top, psi, h, 0.0);
    ASSERT_TRUE(res.ok()) << res.message;
    const perception::CornerMeasurement m =
        test::observe(a, k, cube, res.q_rad, test::top_pose(top, psi), 0.0);
    Corners2d seen;
    for (int i = 0; i < kNumCorners; ++i) {
      ASSERT_TRUE(m.visible[i]);
      seen[i] = m.px[i];
    }
    const auto order = clockwise_order(seen);
    for (int i = 0; i < kNumCorners; ++i) EXPECT_LT((seen[order[i]] - ref.px[i]).norm(), 1e-6) << i;
  }
  // clockwise from the top-left corner
  EXPECT_LT(ref.px[0].x(), ref.px[1].x());
  EXPECT_LT(ref.px[1].y(), ref.px[2].y());
  EXPECT_GT(ref.px[2].x(), ref.px[3].x());
  EXPECT_THROW(reference_features(a, k, cube, 0.0), std::invalid_argument);
  EXPECT_THROW(reference_features(a, k, cube, -0.01), std::invalid_argument);
  // the tilted camera keeps the face in view down to the last centimetres of the descent
  EXPECT_NO_THROW(reference_features(a, k, cube, 0.01));
}

}  // namespace
}  // namespace vsgrasp::control
