// Point features: the interaction matrix against finite differences of the projection of a point seen by a
// moving camera, the full image Jacobian against finite differences through the arm's FK, eq. (14), the
// corner order, the depth estimate, the damped pseudo-inverse and whole-vector saturation.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/SVD>
#include <random>

#include "control/command_math.h"
#include "control/ibvs_controller.h"
#include "control/image_features.h"
#include "test_scene.h"

namespace vsgrasp::control {
namespace {

// Camera moving with twist (v, w) in its own frame for time t: its new pose in the old frame is
// (exp([w] t), v t) (first order in the translation; the central difference below is exact to O(t^2)).
Eigen::Vector2d seen_after(const render::Intrinsics& k, const Eigen::Vector3d& p,
                           const Eigen::Matrix<double, 6, 1>& tw, double t) {
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(tw.tail<3>().norm() * t, tw.tail<3>().normalized()).toRotationMatrix();
  return project_px(k, r.transpose() * (p - tw.head<3>() * t));
}

TEST(ImageFeatures, InteractionMatrixMatchesFiniteDifferencesOfTheProjection) {
  const render::Intrinsics k = test::camera_640x480();
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> lateral(-0.15, 0.15), depth(0.1, 0.8), unit(-1.0, 1.0);
  const double h = 1e-6;
  for (int n = 0; n < 500; ++n) {
    const Eigen::Vector3d p(lateral(rng), lateral(rng), depth(rng));
    Eigen::Matrix<double, 6, 1> tw;
    for (int i = 0; i < 6; ++i) tw(i) = unit(rng);
    const Eigen::Vector2d fd = (seen_after(k, p, tw, h) - seen_after(k, p, tw, -h)) / (2 * h);
    const Eigen::Vector2d px = project_px(k, p);
    const Eigen::Vector2d analytic = point_interaction_px(k, px, p.z()) * tw;
    EXPECT_LT((analytic - fd).norm(), 1e-5 * std::max(1.0, fd.norm())) << p.transpose();
    // pixel form = diag(fx, fy) x normalised form
    const Eigen::Vector2d xn = normalised(k, px);
    EXPECT_NEAR(xn.x(), p.x() / p.z(), 1e-12);
    const PointInteraction ln = point_interaction(xn.x(), xn.y(), p.z());
    EXPECT_LT((point_interaction_px(k, px, p.z()).row(0) - k.fx * ln.row(0)).norm(), 1e-9);
  }
  EXPECT_THROW(point_interaction(0, 0, 0.0), std::invalid_argument);
  EXPECT_THROW(project_px(k, Eigen::Vector3d(0, 0, -1)), std::invalid_argument);
}

// J = L cVe eJe with the true depth of each point equals d(projection of a fixed world point)/dq.
TEST(ImageFeatures, ImageJacobianMatchesFiniteDifferencesThroughTheArm) {
  const ArmKinematics& a = test::arm();
  const TopDownIk ik(a);
  const render::Intrinsics k = test::camera_640x480();
  const CubeModel cube;
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  const double h = 1e-6;
  for (int n = 0; n < 50; ++n) {
    const Eigen::Vector3d top(0.47, 0.0, 0.03);
    IkResult res = pregrasp_ik(ik, cube, top, 0.2, 0.1);
    ASSERT_TRUE(res.ok());
    Vector5d q = res.q_rad;
    for (int i = 0; i < kNumArmJoints; ++i) q(i) += jitter(rng);
    const Eigen::Isometry3d world_T_top = test::top_pose(top, 0.2);
    const auto corners = top_face_corners(cube);
    const Jacobian6x5 cjc = a.camera_jacobian_in_camera(q);
    for (int c = 0; c < kNumCorners; ++c) {
      const Eigen::Vector3d pw = world_T_top * corners[c];
      auto proj = [&](const Vector5d& x) { return project_px(k, a.base_T_camera(x).inverse() * pw); };
      const Eigen::Vector3d pc = a.base_T_camera(q).inverse() * pw;
      const Eigen::Matrix<double, 2, 5> j = point_interaction_px(k, proj(q), pc.z()) * cjc;
      for (int i = 0; i < kNumArmJoints; ++i) {
        Vector5d qp = q, qm = q;
        qp(i) += h;
        qm(i) -= h;
        const Eigen::Vector2d fd = (proj(qp) - proj(qm)) / (2 * h);
        EXPECT_LT((j.col(i) - fd).norm(), 1e-5 * std::max(1.0, fd.norm()))
            << "corner " << c << " joint " << i;
      }
    }
  }
}

TEST(ImageFeatures, MeanCornerErrorIsEq14OverTheUsedCorners) {
  const Corners2d s{Eigen::Vector2d(3, 4), Eigen::Vector2d(10, 10), Eigen::Vector2d(0, 0),
                    Eigen::Vector2d(1, 1)};
  const Corners2d r{Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10), Eigen::Vector2d(6, 8),
                    Eigen::Vector2d(1, 1)};
  EXPECT_DOUBLE_EQ(mean_corner_error_px(s, r), (5.0 + 0.0 + 10.0 + 0.0) / 4);
  EXPECT_DOUBLE_EQ(mean_corner_error_px(s, r, {true, false, true, false}), 7.5);
  EXPECT_TRUE(std::isnan(mean_corner_error_px(s, r, {false, false, false, false})));  // undefined
}

TEST(ImageFeatures, ClockwiseOrderStartsTopLeft) {
  // an axis-aligned square, shuffled: TL (0,0), TR (10,0), BR (10,10), BL (0,10) in image coordinates
  const Corners2d sq{Eigen::Vector2d(10, 10), Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 10),
                     Eigen::Vector2d(10, 0)};
  EXPECT_EQ(clockwise_order(sq), (std::array<int, 4>{1, 3, 0, 2}));
  // rotated by up to +-40 deg the order is the same physical corners
  for (const double deg : {-40.0, -10.0, 25.0, 40.0}) {
    const Eigen::Rotation2Dd rot(deg * std::numbers::pi / 180);
    Corners2d r;
    for (int i = 0; i < 4; ++i) r[i] = rot * (sq[i] - Eigen::Vector2d(5, 5)) + Eigen::Vector2d(200, 100);
    EXPECT_EQ(clockwise_order(r), (std::array<int, 4>{1, 3, 0, 2})) << deg;
  }
}

TEST(ImageFeatures, DepthFromApparentSizeIsExactForAFrontoParallelSquare) {
  const render::Intrinsics k = test::camera_640x480();
  for (const double z : {0.15, 0.24, 0.5}) {
    Corners2d px;
    const double e = 0.05;
    const Eigen::Vector3d c(0.03, -0.06, z);
    const Eigen::Vector3d d[4] = {
        {-e / 2, -e / 2, 0}, {e / 2, -e / 2, 0}, {e / 2, e / 2, 0}, {-e / 2, e / 2, 0}};
    for (int i = 0; i < 4; ++i) px[i] = project_px(k, c + d[i]);
    EXPECT_NEAR(depth_from_apparent_size(k, px, e), z, 1e-12);
  }
}

TEST(CommandMath, DampedPinvIsThePseudoInverseAwayFromSingularitiesAndBoundedNearThem) {
  Eigen::MatrixXd j(8, 5);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> g(0, 100);
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 5; ++c) j(r, c) = g(rng);
  const DampedPinv p = damped_pinv(j, 1e-3, 5.0);
  EXPECT_EQ(p.damping, 0.0);
  EXPECT_LT((p.pinv - j.completeOrthogonalDecomposition().pseudoInverse()).norm(), 1e-12);
  EXPECT_LT((p.pinv * j - Eigen::MatrixXd::Identity(5, 5)).norm(), 1e-10);
  // make it nearly singular: the damped inverse stays bounded by 1 / (2 mu)
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeThinU | Eigen::ComputeThinV);
  Eigen::VectorXd s = svd.singularValues();
  s(4) = 1e-9;
  const Eigen::MatrixXd js = svd.matrixU() * s.asDiagonal() * svd.matrixV().transpose();
  const DampedPinv d = damped_pinv(js, 2.0, 5.0);
  EXPECT_NEAR(d.damping, 5.0, 1e-6);
  EXPECT_LE(d.pinv.jacobiSvd().singularValues()(0), 1.0 / (2 * 5.0) + 1e-9);
}

TEST(CommandMath, WholeVectorSaturationKeepsTheDirection) {
  const Vector5d max = test::arm().max_speed_radps();
  Vector5d q = (Vector5d() << 10, -1, 0.5, 0, 3).finished();
  const Vector5d before = q;
  const double scale = saturate_whole_vector(&q, max);
  EXPECT_LT(scale, 1.0);
  for (int i = 0; i < kNumArmJoints; ++i) EXPECT_LE(std::abs(q(i)), max(i) * (1 + 1e-12));
  EXPECT_NEAR(std::abs(q(0)), max(0), 1e-12);  // the binding joint sits on its limit
  EXPECT_LT((q - scale * before).norm(), 1e-15);
  Vector5d small = 0.01 * Vector5d::Ones();
  EXPECT_EQ(saturate_whole_vector(&small, max), 1.0);
}

}  // namespace
}  // namespace vsgrasp::control
