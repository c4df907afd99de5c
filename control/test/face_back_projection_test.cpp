// Back-projection of the top face onto a horizontal plane of unknown height (face_back_projection.h) against
// the true geometry: for random arm poses (hand tilted up to ~15 deg from vertical) and cube poses in view,
// the per-corner depths, the plane height and the corner positions equal the truth; the single apparent-size
// depth is biased for the tilted camera, which is why it is not the default.
#include <gtest/gtest.h>

#include <random>

#include "control/face_back_projection.h"
#include "control/top_down_ik.h"
#include "test_scene.h"

namespace vsgrasp::control {
namespace {

TEST(FaceBackProjection, BackProjectionRecoversDepthsHeightAndCorners) {
  const ArmKinematics& a = test::arm();
  const TopDownIk ik(a);
  const render::Intrinsics k = test::camera_640x480();
  const CubeModel cube;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> radius(0.42, 0.52), azimuth(-0.5, 0.5), yaw(-3.0, 3.0),
      height(0.02, 0.15), dq(-0.12, 0.12), off(-0.01, 0.01);
  int checked = 0;
  double worst_size_bias = 0.0;
  for (int n = 0; n < 300; ++n) {
    const double r = radius(rng), az = azimuth(rng), psi = yaw(rng), h = height(rng);
    const Eigen::Vector3d top(r * std::cos(az), r * std::sin(az), 0.03 + off(rng));
    const IkResult res = pregrasp_ik(ik, cube, top, psi, h, 0.0);
    if (!res.ok()) continue;
    Vector5d q = res.q_rad;
    for (int j = 1; j < 5; ++j) q(j) += dq(rng);  // tilt the hand off the vertical
    const perception::CornerMeasurement m = test::observe(a, k, cube, q, test::top_pose(top, psi), 0.0);
    if (!(m.visible[0] && m.visible[1] && m.visible[2] && m.visible[3])) continue;
    const Eigen::Isometry3d cam = a.base_T_camera(q);
    Corners2d px;
    for (int i = 0; i < kNumCorners; ++i) px[i] = m.px[i];
    const FaceEstimate f = estimate_horizontal_face(cam, k, px, cube);
    ASSERT_TRUE(f.valid);
    const auto corners = top_face_corners(cube);
    const Eigen::Isometry3d world_T_top = test::top_pose(top, psi);
    EXPECT_NEAR(f.top_z_m, top.z(), 1e-9);
    EXPECT_NEAR(f.camera_height_m, cam.translation().z() - top.z(), 1e-9);
    EXPECT_LT((f.centre_m - top).norm(), 1e-9);
    for (int i = 0; i < kNumCorners; ++i) {
      const Eigen::Vector3d p = world_T_top * corners[i];
      EXPECT_NEAR(f.depth_m[i], (cam.inverse() * p).z(), 1e-9);
      EXPECT_LT((f.corners_m[i] - p).norm(), 1e-9);
      EXPECT_NEAR(depth_on_plane(cam, k, px[i], top.z()), f.depth_m[i], 1e-9);
      EXPECT_LT((point_on_plane(cam, k, px[i], top.z()) - p).norm(), 1e-9);
      const double z_size = depth_from_apparent_size(k, px, cube.size_m.x());
      worst_size_bias = std::max(worst_size_bias, std::abs(z_size - f.depth_m[i]) / f.depth_m[i]);
    }
    ++checked;
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(worst_size_bias, 0.05);  // the apparent-size depth is off by > 5 % somewhere (tilted view)
  std::printf("face geometry: %d poses checked; apparent-size depth worst relative error %.3f\n", checked,
              worst_size_bias);
}

TEST(FaceBackProjection, RaysThatDoNotPointDownAreInvalid) {
  const render::Intrinsics k = test::camera_640x480();
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();  // optical z = world z: every ray points up
  const Corners2d px{Eigen::Vector2d(300, 200), Eigen::Vector2d(340, 200), Eigen::Vector2d(340, 240),
                     Eigen::Vector2d(300, 240)};
  EXPECT_FALSE(estimate_horizontal_face(up, k, px, CubeModel{}).valid);
  EXPECT_TRUE(std::isnan(depth_on_plane(up, k, px[0], -1.0)));
}

}  // namespace
}  // namespace vsgrasp::control
