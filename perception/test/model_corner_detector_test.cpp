// CornerMethod::kModel on synthetic lit images (lit_cube_image.h) against the analytic corners: accuracy
// with noise and blur, shadows over the top face (which break kShading), the pose fit on its own, a finger
// over an edge or a corner (refused, or right corners), the cube cut by the border, no cube, misuse.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <iostream>

#include "perception/corner_detector.h"
#include "perception/cuboid_pose_fit.h"
#include "perception/test/corner_scoring.h"
#include "perception/test/lit_cube_image.h"

namespace vsgrasp::perception {
namespace {

using test::LitCubeImage;
using test::LitCubeSpec;
using test::Poly;
using V2 = Eigen::Vector2d;

PinholeIntrinsics intrinsics_of(const LitCubeSpec& s) {
  PinholeIntrinsics k;
  k.fx = s.fx;
  k.fy = s.fy;
  k.cx = s.cx;
  k.cy = s.cy;
  k.width = s.width;
  k.height = s.height;
  return k;
}

CornerDetectorOptions model_options(const LitCubeSpec& s) {
  CornerDetectorOptions o;
  o.method = CornerMethod::kModel;
  o.model.intrinsics = intrinsics_of(s);
  o.model.cube_size_m = Eigen::Vector3d(s.edge_m, s.edge_m, s.height_m);
  return o;
}

Eigen::Vector3d up_in_camera(const LitCubeSpec& s) { return s.world_T_cam.linear().transpose().col(2); }

RgbImageView view(const LitCubeImage& img) { return RgbImageView{img.rgb.data(), img.width, img.height, 0}; }

// Detects every spec's image (one detector: all specs share the intrinsics of random_lit_view).
test::Accuracy measure(const std::vector<LitCubeSpec>& specs, const std::vector<LitCubeImage>& images) {
  CornerDetector detector(model_options(specs.front()));
  std::size_t i = 0;
  return test::measure(
      images, [&](const LitCubeImage& img) { return detector.detect(view(img), up_in_camera(specs[i++])); });
}

std::vector<LitCubeImage> render_all(const std::vector<LitCubeSpec>& specs) {
  std::vector<LitCubeImage> out;
  for (const LitCubeSpec& s : specs) out.push_back(test::render_lit_cube(s));
  return out;
}

TEST(ModelCornerDetector, AccuracyLitNoiseSigma5WithBlur) {
  const std::vector<LitCubeSpec> specs = test::random_views(100, 20240612, 5.0, true);
  const test::Accuracy a = measure(specs, render_all(specs));
  std::cout << "[model accuracy] 100 lit views, sigma 5, blur 2-4 px: " << test::describe(a) << "\n";
  EXPECT_GE(a.found, 95) << test::describe(a);
  EXPECT_LE(a.rms, 0.5);
  EXPECT_LE(a.max, 2.0);
}

// The gripper's shadow on the top: all of it, half of it (a straight boundary through the middle) or
// one corner. The silhouette does not change, so neither may the corners.
TEST(ModelCornerDetector, ShadowsOnTheTopKeepTheCorners) {
  std::vector<LitCubeSpec> specs = test::random_views(60, 4711, 5.0, true);
  for (std::size_t v = 0; v < specs.size(); ++v) {
    const auto top = test::top_corners_px(specs[v]);
    const int k = static_cast<int>(v % 4);
    const V2 a = top[k], b = top[(k + 1) % 4], c = top[(k + 2) % 4], d = top[(k + 3) % 4];
    switch (v % 3) {
      case 0:
        specs[v].top_shadows = {Poly{a, b, c, d}};
        break;
      case 1:
        specs[v].top_shadows = {Poly{a, b, 0.5 * (b + c), 0.5 * (a + d)}};
        break;
      default:
        specs[v].top_shadows = {Poly{a, 0.6 * a + 0.4 * b, 0.6 * a + 0.4 * d}};
    }
  }
  const test::Accuracy a = measure(specs, render_all(specs));
  std::cout << "[model accuracy] 60 views with a shadow on the top, sigma 5, blur: " << test::describe(a)
            << "\n";
  EXPECT_GE(a.found, 57) << test::describe(a);
  EXPECT_LE(a.rms, 0.5);
  EXPECT_LE(a.max, 2.0);
}

// The fit alone: the outline of a known pose, sampled every pixel, from a start 1 cm and 20° off.
TEST(ModelCornerDetector, PoseFitRecoversAPoseFromItsOutline) {
  PinholeIntrinsics k;
  k.fx = k.fy = 497;
  k.cx = 319.5;
  k.cy = 239.5;
  k.width = 640;
  k.height = 480;
  const Eigen::Vector3d up = Eigen::AngleAxisd(0.2, Eigen::Vector3d(1, 0.3, 0).normalized()) *
                             Eigen::Vector3d(0, -0.1, -1).normalized();
  const CuboidView view(k, Eigen::Vector3d(0.05, 0.05, 0.03), up);
  const CuboidPose truth{0.012, -0.02, 0.09, 0.4};
  std::vector<V2> hull;
  ASSERT_TRUE(view.silhouette(truth, hull));
  std::vector<V2> pts;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const V2 a = hull[i], b = hull[(i + 1) % hull.size()];
    for (double t = 0; t < 1; t += 1.0 / (b - a).norm()) pts.push_back(a + t * (b - a));
  }
  const CuboidFit fit = fit_cuboid_pose(view, pts, {}, CuboidPose{0.022, -0.01, 0.08, 0.75});
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.pose.x_m, truth.x_m, 1e-6);
  EXPECT_NEAR(fit.pose.y_m, truth.y_m, 1e-6);
  EXPECT_NEAR(fit.pose.height_m, truth.height_m, 1e-6);
  EXPECT_NEAR(fit.pose.yaw_rad, truth.yaw_rad, 1e-5);
  EXPECT_LT(fit.rms_px, 1e-4);
}

// Fingers placed by `place`: the silhouette the fit sees is notched. kModel may still find the pose from
// the rest of the outline (then its corners are the cube's, so they must be right: ≤ 2 px), or refuse;
// at least `min_refused` of the 20 views are refused.
void expect_no_wrong_corners(
    const char* what, std::uint64_t seed, int min_refused,
    const std::function<std::vector<Poly>(const LitCubeImage&, std::mt19937_64&)>& place) {
  std::vector<LitCubeSpec> specs = test::random_views(20, seed, 5.0, true);
  std::mt19937_64 rng(seed);
  for (LitCubeSpec& s : specs) s.occluders = place(test::render_lit_cube(LitCubeSpec{s}), rng);
  const test::Accuracy a = measure(specs, render_all(specs));
  std::cout << "[model refusals] " << what << ": " << test::describe(a) << "\n";
  EXPECT_LE(a.max, 2.0) << what << ": " << test::describe(a);
  EXPECT_EQ(a.refused.count("corners not one-to-one with the truth"), 0u);
  EXPECT_GE(a.views - a.found, min_refused) << what << ": " << test::describe(a);
}

TEST(ModelCornerDetector, DarkFingerOverAnEdgeGivesNoWrongCorners) {
  expect_no_wrong_corners("finger across an edge", 21, 15, test::finger_across_an_edge);
}

TEST(ModelCornerDetector, DarkFingerOverACornerGivesNoWrongCorners) {
  expect_no_wrong_corners("finger over a corner", 22, 8, test::finger_over_a_corner);
}

TEST(ModelCornerDetector, CubeCutByTheBorderIsRefused) {
  std::vector<LitCubeSpec> specs = test::random_views(20, 23, 5.0, true);
  int cut = 0;
  for (std::size_t v = 0; v < specs.size(); ++v) {
    LitCubeSpec& s = specs[v];
    const auto top = test::top_corners_px(s);
    const double lo = std::min({top[0].x(), top[1].x(), top[2].x(), top[3].x()});
    const double hi = std::max({top[0].x(), top[1].x(), top[2].x(), top[3].x()});
    s.cx -= v % 2 ? lo + 0.3 * (hi - lo) : hi - 0.3 * (hi - lo) - (s.width - 1);  // 30 % of the top outside
    const LitCubeImage img = test::render_lit_cube(s);
    CornerDetector detector(model_options(s));
    const CornerDetection det = detector.detect(view(img), up_in_camera(s));
    EXPECT_FALSE(det.complete) << "view " << v;
    cut += det.status == FaceStatus::kCutByBorder;
  }
  EXPECT_GE(cut, 18);
}

TEST(ModelCornerDetector, NoCubeIsNotFound) {
  LitCubeSpec s;
  s.world_T_cam = test::camera_looking_down(Eigen::Vector3d(0, 0, 0), 0.3, 0.1, 0.0, 0.0);
  s.world_T_cube.translation() = Eigen::Vector3d(5.0, 5.0, 0.0);  // far outside the view
  s.noise_sigma = 5.0;
  const LitCubeImage img = test::render_lit_cube(s);
  CornerDetector detector(model_options(s));
  const CornerDetection det = detector.detect(view(img), up_in_camera(s));
  EXPECT_EQ(det.status, FaceStatus::kNotFound) << det.reason;
  EXPECT_FALSE(det.complete);
  EXPECT_TRUE(std::isnan(det.px[0].x()));
}

TEST(ModelCornerDetector, MisuseThrows) {
  LitCubeSpec s;
  s.world_T_cam = test::camera_looking_down(Eigen::Vector3d(0, 0, 0.03), 0.3, 0.1, 0.0, 0.0);
  const LitCubeImage img = test::render_lit_cube(s);
  CornerDetector detector(model_options(s));
  EXPECT_THROW(detector.detect(view(img)), std::invalid_argument);  // no attitude
  const std::vector<std::uint8_t> small(3 * 320 * 240, 0);
  EXPECT_THROW(detector.detect(RgbImageView{small.data(), 320, 240, 0}, up_in_camera(s)),
               std::invalid_argument);
  CornerDetectorOptions bad = model_options(s);
  bad.model.cube_size_m.z() = -0.03;
  EXPECT_THROW(CornerDetector{bad}, std::invalid_argument);
  bad = model_options(s);
  bad.model.intrinsics.fx = 0;
  EXPECT_THROW(CornerDetector{bad}, std::invalid_argument);
  bad = model_options(s);
  bad.model.max_unsupported_fraction = 1.5;
  EXPECT_THROW(CornerDetector{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace vsgrasp::perception
