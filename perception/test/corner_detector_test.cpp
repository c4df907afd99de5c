// Corner detection on rendered images against the analytic projection of the cube's top corners, and the
// refusals: face cut by the border, hidden in part by a finger, absent. A lit face (whitened towards
// grey) next to a coloured shadow is found with the lit-scene options; a dark grey strip is still a finger.
#include <gtest/gtest.h>

#include <iostream>

#include "perception/corner_detector.h"
#include "perception/test/corner_scoring.h"
#include "perception/test/corner_test_scene.h"

namespace vsgrasp::perception {
namespace {

using test::CubeScene;

#define REQUIRE_RENDERER(r)          \
  std::string why_;                  \
  auto r = test::try_renderer(why_); \
  if (!r) GTEST_SKIP() << "EGL cannot start on this machine: " << why_;

CornerDetectorOptions options_for_scene() {
  CornerDetectorOptions o;
  o.face_rgb = test::kTopRgb;
  return o;
}

using test::corner_errors;

struct Pose {
  CubeScene scene;
  render::Camera cam;
  std::array<Eigen::Vector2d, 4> truth;
};

// A random cube/camera pose; `want` selects whether all corners must lie `margin` inside the image.
Pose random_pose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Pose p;
  p.scene = test::make_cube_scene(0.05 * uni(rng), 0.05 * uni(rng), M_PI * uni(rng));
  const Eigen::Vector3d top = p.scene.world_T_cube * Eigen::Vector3d(0, 0, test::kCubeHeight / 2);
  const Eigen::Vector3d target = top + Eigen::Vector3d(0.03 * uni(rng), 0.03 * uni(rng), 0);
  p.cam = test::look_at(target, 0.3 + 0.1 * uni(rng), 0.2 + 0.2 * uni(rng), M_PI * uni(rng), M_PI * uni(rng));
  const auto corners = p.scene.top_corners_w();
  for (int k = 0; k < 4; ++k) p.truth[k] = test::project_px(p.cam, corners[k]);
  return p;
}

bool all_inside(const Pose& p, double margin) {
  for (const auto& c : p.truth)
    if (c.x() < margin || c.y() < margin || c.x() > p.cam.intrinsics.width - 1 - margin ||
        c.y() > p.cam.intrinsics.height - 1 - margin)
      return false;
  return true;
}

TEST(CornerDetector, AccuracyOverRandomPosesCleanAndNoisy) {
  REQUIRE_RENDERER(r);
  CornerDetector detector(options_for_scene());
  std::mt19937_64 rng(20240611);
  std::mt19937_64 noise_rng(99);
  double ss_clean = 0, ss_noisy = 0, max_clean = 0, max_noisy = 0;
  int n = 0, poses = 0;
  for (int tries = 0; poses < 200 && tries < 5000; ++tries) {
    const Pose p = random_pose(rng);
    if (!all_inside(p, 4.0)) continue;
    ++poses;
    const render::RenderResult img = r->render(p.scene.scene, p.cam, render::RenderOutputs::kRgb);
    const CornerDetection clean = detector.detect(test::view_of(img));
    ASSERT_TRUE(clean.complete) << "pose " << poses << ": status " << to_string(clean.status) << " ("
                                << clean.reason << ")";
    const std::vector<double> e = corner_errors(clean, p.truth);
    ASSERT_EQ(e.size(), 4u) << "pose " << poses << ": corners not one-to-one with the truth";
    const std::vector<std::uint8_t> noisy_rgb = test::add_noise(img.rgb, 2.0, noise_rng);
    if (poses == 1) {
      ASSERT_NE(noisy_rgb, img.rgb);  // the noise is really there
    }
    const CornerDetection noisy = detector.detect(RgbImageView{noisy_rgb.data(), img.width, img.height, 0});
    ASSERT_TRUE(noisy.complete) << "pose " << poses << " with noise: status " << to_string(noisy.status);
    const std::vector<double> en = corner_errors(noisy, p.truth);
    ASSERT_EQ(en.size(), 4u);
    for (int k = 0; k < 4; ++k) {
      ss_clean += e[k] * e[k];
      ss_noisy += en[k] * en[k];
      max_clean = std::max(max_clean, e[k]);
      max_noisy = std::max(max_noisy, en[k]);
      EXPECT_TRUE(clean.visible[k]);
      EXPECT_GT(clean.confidence[k], 0.0);
    }
    n += 4;
  }
  ASSERT_EQ(poses, 200);
  const double rms_clean = std::sqrt(ss_clean / n), rms_noisy = std::sqrt(ss_noisy / n);
  std::cout << "[corner accuracy] 200 poses 640x480: clean RMS " << rms_clean << " px, max " << max_clean
            << " px; noise sigma=2: RMS " << rms_noisy << " px, max " << max_noisy << " px\n";
  RecordProperty("rms_clean_px", std::to_string(rms_clean));
  RecordProperty("rms_noisy_px", std::to_string(rms_noisy));
  EXPECT_LE(rms_clean, 0.3);
  EXPECT_LE(max_clean, 1.0);
  EXPECT_LE(rms_noisy, 0.5);
}

TEST(CornerDetector, FaceCutByBorderIsFlagged) {
  REQUIRE_RENDERER(r);
  CornerDetector detector(options_for_scene());
  std::mt19937_64 rng(5);
  int poses = 0, cut = 0;
  for (int tries = 0; poses < 40 && tries < 20000; ++tries) {
    Pose p = random_pose(rng);
    // slide the camera sideways so that one to three corners fall outside the image
    std::uniform_real_distribution<double> shift(-0.12, 0.12);
    p.cam.world_T_optical.translation() +=
        p.cam.world_T_optical.linear() * Eigen::Vector3d(shift(rng), shift(rng), 0);
    const auto corners = p.scene.top_corners_w();
    int outside = 0;
    for (int k = 0; k < 4; ++k) {
      p.truth[k] = test::project_px(p.cam, corners[k]);
      const auto& c = p.truth[k];
      outside += c.x() < 0 || c.y() < 0 || c.x() > 639 || c.y() > 479;
    }
    if (outside < 1 || outside > 3) continue;
    ++poses;
    const CornerDetection det =
        detector.detect(test::view_of(r->render(p.scene.scene, p.cam, render::RenderOutputs::kRgb)));
    EXPECT_FALSE(det.complete) << "pose " << poses << ": a complete set returned for a cut face";
    for (int k = 0; k < 4; ++k) EXPECT_FALSE(det.visible[k]);
    EXPECT_TRUE(det.status == FaceStatus::kCutByBorder || det.status == FaceStatus::kNotFound)
        << to_string(det.status);
    cut += det.status == FaceStatus::kCutByBorder;
  }
  ASSERT_EQ(poses, 40);
  EXPECT_GE(cut, 36);  // kNotFound only where the visible sliver is below min_area_px
}

TEST(CornerDetector, FingerOverACornerIsFlagged) {
  REQUIRE_RENDERER(r);
  CornerDetector detector(options_for_scene());
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  int poses = 0, occluded = 0;
  for (int tries = 0; poses < 40 && tries < 5000; ++tries) {
    Pose p = random_pose(rng);
    if (!all_inside(p, 4.0)) continue;
    ++poses;
    // finger between the camera and corner k: on the ray to the corner, 5–30 mm above the face,
    // shifted a few mm so that it hides the corner by different amounts
    const int k = poses % 4;
    const Eigen::Vector3d corner = p.scene.top_corners_w()[k];
    const Eigen::Vector3d cam_pos = p.cam.world_T_optical.translation();
    const double gap = 0.005 + 0.0125 * (uni(rng) + 1);
    const double mid_z = corner.z() + gap + 0.02;
    const Eigen::Vector3d on_ray =
        corner + (mid_z - corner.z()) / (cam_pos.z() - corner.z()) * (cam_pos - corner);
    test::add_finger(p.scene, on_ray.x() + 0.003 * uni(rng), on_ray.y() + 0.003 * uni(rng), corner.z() + gap,
                     M_PI * uni(rng));
    const CornerDetection det =
        detector.detect(test::view_of(r->render(p.scene.scene, p.cam, render::RenderOutputs::kRgb)));
    EXPECT_FALSE(det.complete) << "pose " << poses << ": finger over corner " << k
                               << " but a complete set, status " << to_string(det.status);
    occluded += det.status == FaceStatus::kOccluded;
  }
  ASSERT_EQ(poses, 40);
  EXPECT_GE(occluded, 36);
}

TEST(CornerDetector, FingerAcrossOrInsideTheFaceIsFlagged) {
  REQUIRE_RENDERER(r);
  CornerDetector detector(options_for_scene());
  const double top_z = test::kTrayTop + test::kCubeHeight;
  struct Case {
    const char* what;
    Eigen::Vector2d xy;
    double yaw;
    Eigen::Vector3d size;
  };
  const Case cases[] = {
      {"finger tip over the middle (hole)", {0.0, 0.0}, 0.3, {0.01, 0.01, 0.04}},
      {"finger across the face (split in two)", {0.0, 0.0}, 0.2, {0.01, 0.08, 0.04}},
      {"finger along one edge (face shrunk to a quad)", {0.02, 0.0}, 0.0, {0.015, 0.08, 0.04}},
  };
  for (const Case& c : cases) {
    CubeScene s = test::make_cube_scene(0, 0, 0.0);
    test::add_finger(s, c.xy.x(), c.xy.y(), top_z + 0.01, c.yaw, c.size);
    const render::Camera cam = test::look_at({0, 0, top_z}, 0.3, 0.15, 0.5, 0.2);
    const CornerDetection det =
        detector.detect(test::view_of(r->render(s.scene, cam, render::RenderOutputs::kRgb)));
    EXPECT_FALSE(det.complete) << c.what;
    EXPECT_EQ(det.status, FaceStatus::kOccluded) << c.what << ": " << to_string(det.status);
  }
}

TEST(CornerDetector, NoCubeIsNotFound) {
  REQUIRE_RENDERER(r);
  CornerDetector detector(options_for_scene());
  CubeScene s = test::make_cube_scene(0, 0, 0);
  s.scene.primitives.pop_back();
  const CornerDetection det =
      detector.detect(test::view_of(r->render(s.scene, test::look_at({0, 0, 0.05}, 0.3, 0.1, 0, 0))));
  EXPECT_EQ(det.status, FaceStatus::kNotFound);
  EXPECT_FALSE(det.complete);
  EXPECT_TRUE(std::isnan(det.px[0].x()));
}

// Without the renderer: quads rasterised here by the pixel-centre rule, as GL does.
TEST(CornerDetector, SyntheticQuadsWithoutRenderer) {
  CornerDetector detector;  // default face colour (0.1, 0.8, 0.2)
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const int w = 320, h = 240;
  double ss = 0, mx = 0;
  for (int trial = 0; trial < 50; ++trial) {
    // a perspective-looking quad: a square of half-size ~40 px turned, its corners jittered by ±8 px
    const Eigen::Vector2d c(160 + 60 * uni(rng), 120 + 40 * uni(rng));
    const double a = M_PI * uni(rng), half = 30 + 10 * uni(rng);
    std::array<Eigen::Vector2d, 4> q;
    for (int k = 0; k < 4; ++k)
      q[k] = c +
             half * std::sqrt(2.0) * Eigen::Vector2d(std::cos(a + k * M_PI / 2), std::sin(a + k * M_PI / 2)) +
             Eigen::Vector2d(8 * uni(rng), 8 * uni(rng));
    std::vector<std::uint8_t> rgb(w * h * 3);
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        // inside when on the same side of all four edges (q is clockwise on screen for a = k·90° steps)
        bool in = true;
        for (int k = 0; k < 4; ++k) {
          const Eigen::Vector2d e = q[(k + 1) % 4] - q[k], p = Eigen::Vector2d(u, v) - q[k];
          in &= e.x() * p.y() - e.y() * p.x() > 0;
        }
        std::uint8_t* px = &rgb[3 * (v * w + u)];
        px[0] = in ? 20 : 200;
        px[1] = in ? 170 : 190;
        px[2] = in ? 45 : 185;
      }
    const CornerDetection det = detector.detect(RgbImageView{rgb.data(), w, h, 0});
    ASSERT_TRUE(det.complete) << "trial " << trial << ": " << to_string(det.status);
    const std::vector<double> e = corner_errors(det, q);
    ASSERT_EQ(e.size(), 4u);
    for (double x : e) {
      ss += x * x;
      mx = std::max(mx, x);
    }
  }
  EXPECT_LE(std::sqrt(ss / 200), 0.3);
  EXPECT_LE(mx, 1.0);
}

// A face of the lit renderer's colour (the flat (0.1, 0.8, 0.2) whitened 20 % towards grey, as measured on
// a lit frame) on a blue tray, with a dark strip 1–6 px beyond its right edge: a bluish shadow or a grey
// finger.
TEST(CornerDetector, LitFaceBesideAShadowIsFoundAndAGreyStripIsStillAFinger) {
  const int w = 320, h = 240;
  const std::array<Eigen::Vector2d, 4> q = {Eigen::Vector2d(121.3, 80.6), Eigen::Vector2d(201.7, 83.2),
                                            Eigen::Vector2d(199.1, 161.4), Eigen::Vector2d(118.8, 158.9)};
  const auto image = [&](std::array<std::uint8_t, 3> strip) {
    std::vector<std::uint8_t> rgb(w * h * 3);
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        double right = 1e9;  // signed distance beyond the right edge (q1 -> q2)
        bool in = true;
        for (int k = 0; k < 4; ++k) {
          const Eigen::Vector2d e = q[(k + 1) % 4] - q[k], p = Eigen::Vector2d(u, v) - q[k];
          const double cross = e.x() * p.y() - e.y() * p.x();
          in &= cross > 0;
          if (k == 1) right = -cross / e.norm();
        }
        const bool beside = !in && right > 1 && right < 6 && v > 86 && v < 158;
        const std::array<std::uint8_t, 3> c = in       ? std::array<std::uint8_t, 3>{48, 215, 72}
                                              : beside ? strip
                                                       : std::array<std::uint8_t, 3>{90, 100, 160};
        std::copy(c.begin(), c.end(), &rgb[3 * (v * w + u)]);
      }
    return rgb;
  };
  const std::array<std::uint8_t, 3> shadow = {20, 26, 52}, finger = {28, 28, 28};
  CornerDetectorOptions lit;
  lit.max_whitening = 0.6;
  lit.occluder_grey_tolerance = 0.07;
  auto img = image(shadow);
  EXPECT_FALSE(CornerDetector{}.detect(RgbImageView{img.data(), w, h, 0}).complete)
      << "the flat colour's tolerance alone should miss the whitened face";
  const CornerDetection found = CornerDetector{lit}.detect(RgbImageView{img.data(), w, h, 0});
  ASSERT_TRUE(found.complete) << to_string(found.status) << ": " << found.reason;
  for (double e : corner_errors(found, q)) EXPECT_LE(e, 1.0);
  CornerDetectorOptions no_grey_test = lit;
  no_grey_test.occluder_grey_tolerance = 0.0;
  EXPECT_EQ(CornerDetector{no_grey_test}.detect(RgbImageView{img.data(), w, h, 0}).status,
            FaceStatus::kOccluded)
      << "without the grey test the shadow counts as a finger";
  img = image(finger);
  EXPECT_EQ(CornerDetector{lit}.detect(RgbImageView{img.data(), w, h, 0}).status, FaceStatus::kOccluded);
  lit.max_whitening = 1.0;
  EXPECT_THROW(CornerDetector{lit}, std::invalid_argument);
}

TEST(CornerDetector, RejectsBadInput) {
  CornerDetectorOptions bad;
  bad.face_rgb = Eigen::Vector3f::Zero();
  EXPECT_THROW(CornerDetector{bad}, std::invalid_argument);
  CornerDetector detector;
  EXPECT_THROW(detector.detect(RgbImageView{}), std::invalid_argument);
  std::vector<std::uint8_t> rgb(30);
  EXPECT_THROW(detector.detect(RgbImageView{rgb.data(), 10, 1, 20}), std::invalid_argument);
}

}  // namespace
}  // namespace vsgrasp::perception
