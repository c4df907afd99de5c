// The GL projection/view matrices against the analytic pinhole projection (docs/design.md §3).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sim/render/projection.h"

namespace vsgrasp::render {
namespace {

TEST(Intrinsics, FromVerticalFov) {
  const Intrinsics k = Intrinsics::from_vertical_fov(640, 480, 2.0 * std::atan(0.75));
  EXPECT_NEAR(k.fy, 320.0, 1e-9);  // (H/2)/tan(fov/2) = 240/0.75
  EXPECT_NEAR(k.fx, k.fy, 1e-12);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
  EXPECT_THROW(Intrinsics::from_vertical_fov(640, 480, 60.0), std::invalid_argument);  // degrees by mistake
  EXPECT_THROW(Intrinsics::from_vertical_fov(0, 480, 1.0), std::invalid_argument);
}

// Window coordinates (x_w, y_w) from the GL pipeline, then the row flip, must give the analytic (u, v)
// with the centre of pixel (i, j) at (i, j): u = x_w − 0.5, v = H − 0.5 − y_w.
TEST(Projection, GlMatricesMatchPinhole) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Camera cam;
    cam.intrinsics.width = 320 + static_cast<int>(160 * (uni(rng) + 1));
    cam.intrinsics.height = 240 + static_cast<int>(120 * (uni(rng) + 1));
    cam.intrinsics.fx = 400 + 100 * uni(rng);
    cam.intrinsics.fy = 400 + 100 * uni(rng);
    cam.intrinsics.cx = cam.intrinsics.width / 2.0 + 20 * uni(rng);
    cam.intrinsics.cy = cam.intrinsics.height / 2.0 + 20 * uni(rng);
    cam.world_T_optical =
        Eigen::Translation3d(uni(rng), uni(rng), uni(rng)) *
        Eigen::AngleAxisd(3.0 * uni(rng), Eigen::Vector3d(uni(rng), uni(rng), uni(rng)).normalized());
    const Eigen::Vector3d p_c(0.3 * uni(rng), 0.3 * uni(rng), 0.5 + 0.4 * (uni(rng) + 1));
    const Eigen::Vector3d p_w = cam.world_T_optical * p_c;
    const auto uv = project(cam, p_w);
    ASSERT_TRUE(uv.has_value());
    const Eigen::Vector4d clip =
        gl_projection(cam.intrinsics) * gl_view(cam.world_T_optical) * p_w.homogeneous();
    const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
    const double xw = (ndc.x() + 1) * cam.intrinsics.width / 2,
                 yw = (ndc.y() + 1) * cam.intrinsics.height / 2;
    EXPECT_NEAR(xw - 0.5, uv->x(), 1e-9);
    EXPECT_NEAR(cam.intrinsics.height - 0.5 - yw, uv->y(), 1e-9);
    // depth: window depth back to metres is the optical z
    const double d = (ndc.z() + 1) / 2;
    EXPECT_NEAR(depth_from_window(d, cam.intrinsics.near_m, cam.intrinsics.far_m), p_c.z(), 1e-9);
  }
}

TEST(Projection, BehindCameraIsEmpty) {
  Camera cam;
  cam.intrinsics = Intrinsics::from_vertical_fov(64, 48, 1.0);
  EXPECT_FALSE(project(cam, Eigen::Vector3d(0, 0, -1)).has_value());
  EXPECT_TRUE(project(cam, Eigen::Vector3d(0, 0, 1)).has_value());
}

TEST(Projection, RejectsBadIntrinsics) {
  Intrinsics k = Intrinsics::from_vertical_fov(64, 48, 1.0);
  k.near_m = 0;
  EXPECT_THROW(gl_projection(k), std::invalid_argument);
  k = Intrinsics::from_vertical_fov(64, 48, 1.0);
  k.fx = -1;
  EXPECT_THROW(gl_projection(k), std::invalid_argument);
}

}  // namespace
}  // namespace vsgrasp::render
