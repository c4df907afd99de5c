// CornerMethod::kShading on synthetic lit images (lit_cube_image.h: one-colour cube, Lambert + Blinn-Phong,
// its shadow, motion blur, noise) against the analytic corners, and its refusals: top face cut by the
// border, a dark finger over an edge, a corner or along a whole edge, a dark blob over the middle.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <iostream>
#include <map>

#include "perception/corner_detector.h"
#include "perception/test/corner_scoring.h"
#include "perception/test/corner_test_scene.h"
#include "perception/test/lit_cube_image.h"

namespace vsgrasp::perception {
namespace {

using test::Accuracy;
using test::corner_errors;
using test::describe;
using test::finger;
using test::image_edge;
using test::ImageEdge;
using test::LitCubeImage;
using test::LitCubeSpec;
using test::Poly;
using test::random_views;
using V2 = Eigen::Vector2d;

CornerDetectorOptions shading_options() {
  CornerDetectorOptions o;
  o.method = CornerMethod::kShading;
  return o;
}

RgbImageView view(const LitCubeImage& img) { return RgbImageView{img.rgb.data(), img.width, img.height, 0}; }

Accuracy measure(const std::vector<LitCubeImage>& images, CornerDetector& detector) {
  return test::measure(images, [&](const LitCubeImage& img) { return detector.detect(view(img)); });
}

// The 100 views of the accuracy goal (σ = 5, blur 2–4 px), drawn once for the tests that share them.
const std::vector<LitCubeImage>& goal_images() {
  static const std::vector<LitCubeImage> images = [] {
    std::vector<LitCubeImage> out;
    for (const LitCubeSpec& s : random_views(100, 20240612, 5.0, true))
      out.push_back(test::render_lit_cube(s));
    return out;
  }();
  return images;
}

TEST(ShadedCornerDetector, DefaultMethodIsTopColour) {
  EXPECT_EQ(CornerDetectorOptions{}.method, CornerMethod::kTopColour);
  CornerDetector detector;
  EXPECT_EQ(detector.last_segmentation(), nullptr);
}

TEST(ShadedCornerDetector, AccuracyLitNoiseSigma5WithBlur) {
  CornerDetector detector(shading_options());
  const Accuracy a = measure(goal_images(), detector);
  std::cout << "[shading accuracy] 100 lit views, sigma 5, blur 2-4 px: " << describe(a) << "\n";
  RecordProperty("rms_px", std::to_string(a.rms));
  RecordProperty("max_px", std::to_string(a.max));
  RecordProperty("ms_per_frame", std::to_string(a.ms_per_frame));
  EXPECT_GE(a.found, 95);
  EXPECT_LE(a.rms, 0.5);
  EXPECT_LE(a.max, 2.0);
}

// Without the grey-level refinement (edges from the binary top mask, as kTopColour does) the same views
// come out clearly worse: the refinement is what the accuracy rests on.
TEST(ShadedCornerDetector, GreyLevelEdgesBeatBinaryMaskEdges) {
  CornerDetector grey(shading_options());
  CornerDetectorOptions binary_options = shading_options();
  binary_options.shading.grey_level_edges = false;
  CornerDetector binary(binary_options);
  const Accuracy g = measure(goal_images(), grey), b = measure(goal_images(), binary);
  std::cout << "[shading accuracy] grey-level edges: " << describe(g) << "\n"
            << "[shading accuracy] binary-mask edges: " << describe(b) << "\n";
  EXPECT_LT(g.rms, 0.5 * b.rms);
}

TEST(ShadedCornerDetector, CleanImagesAreSubPixel) {
  CornerDetector detector(shading_options());
  std::vector<LitCubeImage> images;
  for (const LitCubeSpec& s : random_views(20, 7, 0.0, false)) images.push_back(test::render_lit_cube(s));
  const Accuracy a = measure(images, detector);
  std::cout << "[shading accuracy] 20 clean lit views: " << describe(a) << "\n";
  EXPECT_EQ(a.found, 20);
  EXPECT_LE(a.rms, 0.15);
  EXPECT_LE(a.max, 0.75);
}

// The known aspect of the top: a square top is found when the detector expects a square and refused
// (kNotAQuad) when it expects a 2:1 rectangle — the check that refuses the lit part of a shadowed top.
TEST(ShadedCornerDetector, OutlineUnlikeTheKnownTopAspectIsRefused) {
  LitCubeSpec s;
  s.world_T_cube = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) * Eigen::Isometry3d::Identity();
  s.world_T_cam = test::camera_looking_down(Eigen::Vector3d(0, 0, s.height_m), 0.27, 0.0, 0.0, 0.3);
  s.noise_sigma = 2.0;
  s.seed = 41;
  const LitCubeImage img = test::render_lit_cube(s);
  CornerDetectorOptions square = shading_options();
  square.shading.top_aspect = 1.0;
  EXPECT_TRUE(CornerDetector(square).detect(view(img)).complete);
  CornerDetectorOptions oblong = shading_options();
  oblong.shading.top_aspect = 2.0;
  const CornerDetection det = CornerDetector(oblong).detect(view(img));
  EXPECT_FALSE(det.complete);
  EXPECT_EQ(det.status, FaceStatus::kNotAQuad);
  EXPECT_EQ(det.reason, "outline unlike the top face's shape");
  CornerDetectorOptions bad = shading_options();
  bad.shading.top_aspect = 0.5;
  EXPECT_THROW(CornerDetector{bad}, std::invalid_argument);
}

// Straight above the cube no side is visible: the silhouette is the top (a single brightness mode).
TEST(ShadedCornerDetector, NoSideVisible) {
  CornerDetector detector(shading_options());
  for (int k = 0; k < 6; ++k) {
    LitCubeSpec s;
    s.world_T_cube = Eigen::AngleAxisd(0.4 * k, Eigen::Vector3d::UnitZ()) * Eigen::Isometry3d::Identity();
    s.world_T_cam =
        test::camera_looking_down(Eigen::Vector3d(0, 0, s.height_m), 0.25 + 0.02 * k, 0.0, 0.0, 0.3 * k);
    const double elev = (55.0 + 5.0 * k) * M_PI / 180;
    s.to_light = Eigen::Vector3d(std::cos(elev) * std::cos(k), std::cos(elev) * std::sin(k), std::sin(elev));
    s.noise_sigma = 5.0;
    s.blur_px = V2(3.0, 0.5 * k);
    s.seed = 300 + k;
    const LitCubeImage img = test::render_lit_cube(s);
    ASSERT_EQ(img.sides_visible, 0);
    const CornerDetection det = detector.detect(view(img));
    ASSERT_TRUE(det.complete) << "view " << k << ": " << to_string(det.status) << " (" << det.reason << ")";
    const std::vector<double> e = corner_errors(det, img.top_px);
    ASSERT_EQ(e.size(), 4u);
    for (double x : e) EXPECT_LE(x, 0.75) << "view " << k;
    ASSERT_NE(detector.last_segmentation(), nullptr);
    EXPECT_GT(detector.last_segmentation()->noise_sigma, 3.0);  // the measured noise (true σ = 5)
    EXPECT_LT(detector.last_segmentation()->noise_sigma, 7.0);
  }
}

TEST(ShadedCornerDetector, TopCutByBorderIsRefused) {
  CornerDetector detector(shading_options());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> shift(-0.12, 0.12);
  int views = 0, cut = 0;
  for (int tries = 0; views < 20 && tries < 5000; ++tries) {
    LitCubeSpec s = test::random_lit_view(rng);
    s.world_T_cam.translation() += s.world_T_cam.linear() * Eigen::Vector3d(shift(rng), shift(rng), 0);
    s.noise_sigma = 5.0;
    s.blur_px = V2(2.0, 2.0);
    s.seed = 400 + views;
    int outside = 0;
    for (const V2& c : test::top_corners_px(s))
      outside += c.x() < 0 || c.y() < 0 || c.x() > 639 || c.y() > 479;
    if (outside < 1 || outside > 3) continue;
    ++views;
    const LitCubeImage img = test::render_lit_cube(s);
    const CornerDetection det = detector.detect(view(img));
    EXPECT_FALSE(det.complete) << "view " << views << ": a complete set for a cut face";
    for (int k = 0; k < 4; ++k) EXPECT_FALSE(det.visible[k]);
    EXPECT_TRUE(det.status == FaceStatus::kCutByBorder || det.status == FaceStatus::kNotFound)
        << "view " << views << ": " << to_string(det.status) << " (" << det.reason << "), corners outside "
        << outside;
    cut += det.status == FaceStatus::kCutByBorder;
  }
  ASSERT_EQ(views, 20);
  EXPECT_GE(cut, 17);  // kNotFound only for slivers below min_area_px
}

// Views with fingers placed by `place` (from the clean image's true corners); all must be refused, at
// least 85 % as kOccluded (the rest kNotAQuad: too little of an edge left), ≥ `min_reason` of them with
// `reason`.
void expect_refused(const char* what, int views, std::uint64_t seed,
                    const std::function<std::vector<Poly>(const LitCubeImage&, std::mt19937_64&)>& place,
                    const char* reason = nullptr, int min_reason = 0) {
  CornerDetector detector(shading_options());
  std::mt19937_64 rng(seed);
  int occluded = 0, with_reason = 0;
  std::map<std::string, int> statuses;
  const std::vector<LitCubeSpec> specs = random_views(views, seed, 5.0, true);
  for (int v = 0; v < views; ++v) {
    LitCubeSpec s = specs[v];
    s.occluders = place(test::render_lit_cube(LitCubeSpec{s}), rng);
    const CornerDetection det = detector.detect(view(test::render_lit_cube(s)));
    EXPECT_FALSE(det.complete) << what << ", view " << v << ": corners invented";
    EXPECT_TRUE(det.status == FaceStatus::kOccluded || det.status == FaceStatus::kNotAQuad)
        << what << ", view " << v << ": " << to_string(det.status) << " (" << det.reason << ")";
    occluded += det.status == FaceStatus::kOccluded;
    with_reason += reason && det.reason == reason;
    std::string key(to_string(det.status));
    key += ": ";
    key += det.reason;
    ++statuses[key];
  }
  std::cout << "[shading refusals] " << what << ":";
  for (const auto& [why, count] : statuses) std::cout << " " << count << "× " << why << ";";
  std::cout << "\n";
  EXPECT_GE(occluded, 0.85 * views) << what;
  if (reason) {
    EXPECT_GE(with_reason, min_reason) << what;
  }
}

TEST(ShadedCornerDetector, DarkFingerOverAnEdgeIsRefused) {
  expect_refused("finger across an edge", 20, 21, test::finger_across_an_edge);
}

TEST(ShadedCornerDetector, DarkFingerOverACornerIsRefused) {
  expect_refused("finger over a corner", 20, 22, test::finger_over_a_corner);
}

// A finger lying along a whole edge leaves a clean but smaller quad; only what lies next to it gives it
// away (the occluder probe).
TEST(ShadedCornerDetector, FingerAlongAWholeEdgeIsRefused) {
  expect_refused(
      "finger along a whole edge", 12, 23,
      [](const LitCubeImage& img, std::mt19937_64& rng) {
        std::uniform_real_distribution<double> u01(0.0, 1.0);
        const ImageEdge e = image_edge(img, static_cast<int>(4 * u01(rng)) % 4);
        const double overlap = 4.0 + 6.0 * u01(rng), half_across = 12.0;
        const V2 c = e.mid + (half_across - overlap) * e.out;
        return std::vector<Poly>{
            finger(c, std::atan2(e.dir.y(), e.dir.x()), 0.5 * e.len + 25.0, half_across)};
      },
      "dark occluder next to an edge", 9);
}

TEST(ShadedCornerDetector, DarkBlobInTheMiddleIsRefused) {
  expect_refused(
      "dark blob in the middle", 12, 24,
      [](const LitCubeImage& img, std::mt19937_64& rng) {
        std::uniform_real_distribution<double> u01(0.0, 1.0);
        V2 centre = V2::Zero();
        for (const V2& c : img.top_px) centre += 0.25 * c;
        const double r = 5.0 + 5.0 * u01(rng);
        Poly disc;
        for (int i = 0; i < 12; ++i)
          disc.push_back(centre + r * V2(std::cos(i * M_PI / 6), std::sin(i * M_PI / 6)));
        return std::vector<Poly>{disc};
      },
      "hole in the face blob", 12);
}

// The gripper's shadow on the middle of the top: object-coloured but dim, a hole in the top only; the
// outline and the corners are untouched.
TEST(ShadedCornerDetector, ShadowOnTheMiddleOfTheTopKeepsTheCorners) {
  CornerDetector detector(shading_options());
  std::vector<LitCubeImage> images;
  for (LitCubeSpec s : random_views(8, 25, 5.0, true)) {
    const LitCubeImage clean = test::render_lit_cube(s);
    V2 centre = V2::Zero();
    for (const V2& c : clean.top_px) centre += 0.25 * c;
    s.top_shadows.push_back(finger(centre, 0.7, 12.0, 6.0));
    images.push_back(test::render_lit_cube(s));
  }
  const Accuracy a = measure(images, detector);
  std::cout << "[shading accuracy] shadow patch on the top: " << describe(a) << "\n";
  EXPECT_EQ(a.found, 8);
  EXPECT_LE(a.max, 2.0);
}

TEST(ShadedCornerDetector, NoCubeIsNotFound) {
  CornerDetector detector(shading_options());
  LitCubeSpec s;
  s.world_T_cam = test::camera_looking_down(Eigen::Vector3d(0, 0, 0), 0.3, 0.1, 0.0, 0.0);
  s.world_T_cube.translation() = Eigen::Vector3d(5.0, 5.0, 0.0);  // far outside the view
  s.noise_sigma = 5.0;
  const LitCubeImage img = test::render_lit_cube(s);
  const CornerDetection det = detector.detect(view(img));
  EXPECT_EQ(det.status, FaceStatus::kNotFound) << det.reason;
  EXPECT_FALSE(det.complete);
  EXPECT_TRUE(std::isnan(det.px[0].x()));
}

TEST(ShadedCornerDetector, RejectsBadOptions) {
  CornerDetectorOptions grey = shading_options();
  grey.shading.object_rgb = Eigen::Vector3f(0.5f, 0.5f, 0.5f);  // no chromaticity to find it by
  EXPECT_THROW(CornerDetector{grey}, std::invalid_argument);
  CornerDetectorOptions zero = shading_options();
  zero.shading.object_rgb = Eigen::Vector3f::Zero();
  EXPECT_THROW(CornerDetector{zero}, std::invalid_argument);
  CornerDetectorOptions window = shading_options();
  window.shading.search_half_width_px = 2;
  EXPECT_THROW(CornerDetector{window}, std::invalid_argument);
}

// The project's renderer (flat shading, light from above) with a one-colour cube: no colour of the top's
// own is needed.
TEST(ShadedCornerDetector, RenderedOneColourCube) {
  std::string why;
  auto r = test::try_renderer(why);
  if (!r) GTEST_SKIP() << "EGL cannot start on this machine: " << why;
  CornerDetector detector(shading_options());
  std::mt19937_64 rng(31), noise_rng(32);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  std::vector<LitCubeImage> images;
  for (int tries = 0; images.size() < 40 && tries < 2000; ++tries) {
    test::CubeScene scene = test::make_cube_scene(0.05 * uni(rng), 0.05 * uni(rng), M_PI * uni(rng));
    scene.scene.primitives.back().has_top_rgb = false;  // the cube in its body colour on all faces
    const Eigen::Vector3d top = scene.world_T_cube * Eigen::Vector3d(0, 0, test::kCubeHeight / 2);
    const render::Camera cam =
        test::look_at(top + Eigen::Vector3d(0.03 * uni(rng), 0.03 * uni(rng), 0), 0.3 + 0.1 * uni(rng),
                      0.2 + 0.2 * uni(rng), M_PI * uni(rng), M_PI * uni(rng));
    LitCubeImage img;
    bool inside = true;
    const auto corners = scene.top_corners_w();
    for (int k = 0; k < 4; ++k) {
      img.top_px[k] = test::project_px(cam, corners[k]);
      inside = inside && img.top_px[k].x() > 6 && img.top_px[k].y() > 6 && img.top_px[k].x() < 633 &&
               img.top_px[k].y() < 473;
    }
    if (!inside) continue;
    const render::RenderResult rr = r->render(scene.scene, cam, render::RenderOutputs::kRgb);
    img.width = rr.width;
    img.height = rr.height;
    img.rgb = test::add_noise(rr.rgb, 4.0, noise_rng);
    images.push_back(std::move(img));
  }
  ASSERT_EQ(images.size(), 40u);
  const Accuracy a = measure(images, detector);
  std::cout << "[shading accuracy] 40 rendered one-colour cubes, sigma 4: " << describe(a) << "\n";
  EXPECT_GE(a.found, 38);
  EXPECT_LE(a.rms, 0.5);
  EXPECT_LE(a.max, 2.0);
}

// The renderer's fingers (dark boxes 5–30 mm above the face) over a corner, over the middle, across and
// along an edge of a one-colour cube, with noise: never a complete set.
TEST(ShadedCornerDetector, RenderedFingersAreRefused) {
  std::string why;
  auto r = test::try_renderer(why);
  if (!r) GTEST_SKIP() << "EGL cannot start on this machine: " << why;
  CornerDetector detector(shading_options());
  std::mt19937_64 rng(41), noise_rng(42);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  int views = 0, occluded = 0;
  for (int tries = 0; views < 24 && tries < 2000; ++tries) {
    test::CubeScene scene = test::make_cube_scene(0.05 * uni(rng), 0.05 * uni(rng), M_PI * uni(rng));
    scene.scene.primitives.back().has_top_rgb = false;
    const Eigen::Vector3d top = scene.world_T_cube * Eigen::Vector3d(0, 0, test::kCubeHeight / 2);
    const render::Camera cam =
        test::look_at(top + Eigen::Vector3d(0.03 * uni(rng), 0.03 * uni(rng), 0), 0.3 + 0.1 * uni(rng),
                      0.2 + 0.2 * uni(rng), M_PI * uni(rng), M_PI * uni(rng));
    bool inside = true;
    for (const Eigen::Vector3d& c : scene.top_corners_w()) {
      const V2 px = test::project_px(cam, c);
      inside = inside && px.x() > 6 && px.y() > 6 && px.x() < 633 && px.y() < 473;
    }
    if (!inside) continue;
    // on the ray from the camera to corner k, 5–30 mm above the face, shifted by a few mm
    const int k = views % 4;
    const Eigen::Vector3d corner = scene.top_corners_w()[k], cam_pos = cam.world_T_optical.translation();
    const double gap = 0.005 + 0.0125 * (uni(rng) + 1);
    const Eigen::Vector3d on_ray = corner + (gap + 0.02) / (cam_pos.z() - corner.z()) * (cam_pos - corner);
    test::add_finger(scene, on_ray.x() + 0.003 * uni(rng), on_ray.y() + 0.003 * uni(rng), corner.z() + gap,
                     M_PI * uni(rng));
    ++views;
    const render::RenderResult rr = r->render(scene.scene, cam, render::RenderOutputs::kRgb);
    const std::vector<std::uint8_t> rgb = test::add_noise(rr.rgb, 4.0, noise_rng);
    const CornerDetection det = detector.detect(RgbImageView{rgb.data(), rr.width, rr.height, 0});
    EXPECT_FALSE(det.complete) << "view " << views << ": finger over corner " << k << " but a complete set";
    occluded += det.status == FaceStatus::kOccluded;
  }
  ASSERT_EQ(views, 24);
  EXPECT_GE(occluded, 21);
  const double top_z = test::kTrayTop + test::kCubeHeight;
  struct Case {
    const char* what;
    V2 xy;
    double yaw;
    Eigen::Vector3d size;
  };
  const Case cases[] = {
      {"finger tip over the middle (hole)", {0.0, 0.0}, 0.3, {0.01, 0.01, 0.04}},
      {"finger across the face (split in two)", {0.0, 0.0}, 0.2, {0.01, 0.08, 0.04}},
      {"finger along one edge (face shrunk to a quad)", {0.02, 0.0}, 0.0, {0.015, 0.08, 0.04}},
  };
  for (const Case& c : cases) {
    test::CubeScene s = test::make_cube_scene(0, 0, 0.0);
    s.scene.primitives.back().has_top_rgb = false;
    test::add_finger(s, c.xy.x(), c.xy.y(), top_z + 0.01, c.yaw, c.size);
    const render::RenderResult rr =
        r->render(s.scene, test::look_at({0, 0, top_z}, 0.3, 0.15, 0.5, 0.2), render::RenderOutputs::kRgb);
    const std::vector<std::uint8_t> rgb = test::add_noise(rr.rgb, 4.0, noise_rng);
    const CornerDetection det = detector.detect(RgbImageView{rgb.data(), rr.width, rr.height, 0});
    EXPECT_FALSE(det.complete) << c.what;
    EXPECT_EQ(det.status, FaceStatus::kOccluded)
        << c.what << ": " << to_string(det.status) << " (" << det.reason << ")";
  }
}

// The figures in docs/perception.md: σ ∈ {0, 2, 5, 10} × blur off / on over 100 views each. Slow (800
// images); run with --gtest_also_run_disabled_tests.
TEST(ShadedCornerDetector, DISABLED_AccuracyTable) {
  CornerDetector detector(shading_options());
  for (const double sigma : {0.0, 2.0, 5.0, 10.0})
    for (const bool blur : {false, true}) {
      std::vector<LitCubeImage> images;
      for (const LitCubeSpec& s : random_views(100, 20240613, sigma, blur))
        images.push_back(test::render_lit_cube(s));
      std::cout << "[shading table] sigma " << sigma << (blur ? ", blur 2-4 px: " : ", no blur: ")
                << describe(measure(images, detector)) << "\n";
    }
}

}  // namespace
}  // namespace vsgrasp::perception
