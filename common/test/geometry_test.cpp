// The reach band (containment and the stroke along a line) and the pinhole camera (projection against
// K, the pixel-centre convention of docs/design.md §3).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/pinhole_camera.h"
#include "common/reach_band.h"

namespace vsgrasp {
namespace {

TEST(ReachBand, ContainsTheAnnulusWithinTheAzimuthLimit) {
  const ReachBand band{0.35, 0.55, 90};
  EXPECT_TRUE(band.contains({0.45, 0.0}));
  EXPECT_FALSE(band.contains({0.30, 0.0}));   // inside the inner radius
  EXPECT_FALSE(band.contains({0.60, 0.0}));   // beyond the outer one
  EXPECT_FALSE(band.contains({-0.45, 0.0}));  // azimuth 180 deg > 90 deg
  EXPECT_TRUE(band.contains({0.0, 0.45}));    // azimuth 90 deg, on the limit
}

TEST(ReachBand, StrokeEndsAtTheOuterRadius) {
  const ReachBand band{0.35, 0.55, 180};
  EXPECT_NEAR(band.stroke({0.40, 0.0}, {1.0, 0.0}), 0.15, 1e-6);
  EXPECT_EQ(band.stroke({0.10, 0.0}, {1.0, 0.0}), 0.0);  // starts outside
}

TEST(PinholeCamera, ProjectsTheOpticalAxisOntoThePrincipalPoint) {
  const PinholeIntrinsics k = PinholeIntrinsics::from_vertical_fov(640, 480, std::numbers::pi / 3.0);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);  // (W - 1) / 2: the centre of pixel (i, j) is at (i, j)
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
  EXPECT_NEAR(k.fy, 240.0 / std::tan(std::numbers::pi / 6.0), 1e-9);
  const auto centre = project_optical(k, {0.0, 0.0, 1.0});
  ASSERT_TRUE(centre.has_value());
  EXPECT_DOUBLE_EQ(centre->x(), k.cx);
  EXPECT_DOUBLE_EQ(centre->y(), k.cy);
  EXPECT_FALSE(project_optical(k, {0.0, 0.0, -1.0}).has_value());  // behind the camera
  EXPECT_TRUE(in_image(k, *centre));
  EXPECT_FALSE(in_image(k, {-1.0, 10.0}));
}

}  // namespace
}  // namespace vsgrasp
