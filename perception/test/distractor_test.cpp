// Other boxes in view (docs/perception.md, "Distractors"): a box of another colour leaves every detector's
// output exactly as without it; a box of the cube's colour is neither taken for a piece of the face nor,
// once the face was seen (the focus), for the face.
#include <gtest/gtest.h>

#include "perception/corner_detector.h"
#include "perception/corner_tracker.h"
#include "perception/test/corner_test_scene.h"

namespace vsgrasp::perception {
namespace {

using test::CubeScene;

const Eigen::Vector3f kYellow(0.85f, 0.75f, 0.1f);

enum class Look { kTopColour, kOneColour };

// The cube on the tray, seen from 0.4 m; the box (edge `edge_m`) on the table off the tray at (x, y).
CubeScene scene_with_box(Look look, bool lit, const Eigen::Vector3f* box_rgb, double x = 0.2, double y = 0.05,
                         double edge_m = test::kCubeEdge) {
  CubeScene s = test::make_cube_scene(0.01, -0.02, 0.3);
  if (look == Look::kOneColour) s.scene.primitives.back().top_rgb = test::kBodyRgb;
  if (lit) {
    s.scene.lighting.mode = render::LightingMode::kLit;
    s.scene.light_dir = Eigen::Vector3d(-0.3, -0.2, -1.0).normalized();
  }
  if (box_rgb) {
    render::Primitive box =
        test::make_box("clutter_0", {edge_m, edge_m, test::kCubeHeight},
                       Eigen::Translation3d(x, y, test::kCubeHeight / 2) *
                           Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitZ()) * Eigen::Isometry3d::Identity(),
                       *box_rgb);
    box.has_top_rgb = true;
    box.top_rgb = look == Look::kTopColour && *box_rgb == test::kBodyRgb ? test::kTopRgb : *box_rgb;
    s.scene.primitives.push_back(box);
  }
  return s;
}

// as the episodes set them (runs/episode/camera_rig.cpp)
CornerDetectorOptions options_for(CornerMethod method, const render::Camera& cam, bool lit = false) {
  CornerDetectorOptions o;
  o.method = method;
  if (lit) {
    o.max_whitening = 0.6;
    o.occluder_grey_tolerance = 0.07;
  }
  o.shading.object_rgb = test::kBodyRgb;
  o.model.intrinsics = cam.intrinsics;
  o.model.cube_size_m = Eigen::Vector3d(test::kCubeEdge, test::kCubeEdge, test::kCubeHeight);
  return o;
}

struct Case {
  CornerMethod method;
  Look look;
};
const Case kCases[] = {{CornerMethod::kTopColour, Look::kTopColour},
                       {CornerMethod::kShading, Look::kOneColour},
                       {CornerMethod::kModel, Look::kOneColour}};

CornerDetection detect(CornerDetector& d, const render::RenderResult& img, const render::Camera& cam) {
  const Eigen::Vector3d up = cam.world_T_optical.linear().transpose().col(2);
  return d.detect(test::view_of(img), up);
}

void expect_same(const CornerDetection& a, const CornerDetection& b) {
  EXPECT_EQ(a.status, b.status) << a.reason << " / " << b.reason;
  EXPECT_EQ(a.complete, b.complete);
  EXPECT_EQ(a.area_px, b.area_px);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(a.px[k], b.px[k]) << "corner " << k;  // bit for bit
    EXPECT_EQ(a.visible[k], b.visible[k]);
  }
}

double worst_corner_error_px(const CornerDetection& det, const CubeScene& s, const render::Camera& cam) {
  double worst = 0;
  for (const auto& c : s.top_corners_w()) {
    double best = 1e9;
    for (int k = 0; k < 4; ++k) best = std::min(best, (det.px[k] - test::project_px(cam, c)).norm());
    worst = std::max(worst, best);
  }
  return worst;
}

// `bare` with the pixels within 70 px of the box's projection (at 0.2, 0.05) taken from `with`.
render::RenderResult with_box_pasted(const render::RenderResult& bare, const render::RenderResult& with,
                                     const render::Camera& cam) {
  render::RenderResult out = bare;
  const Eigen::Vector2d c = test::project_px(cam, Eigen::Vector3d(0.2, 0.05, test::kCubeHeight));
  int pasted = 0;
  for (int v = 0; v < out.height; ++v)
    for (int u = 0; u < out.width; ++u) {
      if ((Eigen::Vector2d(u, v) - c).norm() > 70) continue;
      for (int ch = 0; ch < 3; ++ch) {
        const std::size_t i = 3 * (static_cast<std::size_t>(v) * out.width + u) + ch;
        pasted += out.rgb[i] != with.rgb[i];
        out.rgb[i] = with.rgb[i];
      }
    }
  EXPECT_GT(pasted, 1000) << "the box is not where it was put";
  return out;
}

TEST(Distractors, ABoxOfAnotherColourChangesNoDetectorsOutput) {
  std::string why;
  auto renderer = test::try_renderer(why);
  if (!renderer) GTEST_SKIP() << why;
  for (const bool lit : {false, true}) {
    for (const Case& c : kCases) {
      const CubeScene bare = scene_with_box(c.look, lit, nullptr);
      const CubeScene with = scene_with_box(c.look, lit, &kYellow);
      for (const double tilt : {0.0, 0.15}) {
        const render::Camera cam = test::look_at(bare.world_T_cube.translation(), 0.4, tilt, 0.7, 0.2);
        const auto img_bare = renderer->render(bare.scene, cam);
        const auto img_with = renderer->render(with.scene, cam);
        ASSERT_NE(img_bare.rgb, img_with.rgb) << "the box is not in view";
        // lit: the shadow map spans every primitive, so the box moves the shadow texels everywhere by a
        // little (the renderer's, no detector's doing); the frame without the box with the box's pixels
        // pasted in is the same frame but for the box
        const render::RenderResult img_test = lit ? with_box_pasted(img_bare, img_with, cam) : img_with;
        CornerDetector d_bare(options_for(c.method, cam, lit)), d_with(options_for(c.method, cam, lit));
        const CornerDetection a = detect(d_bare, img_bare, cam), b = detect(d_with, img_test, cam);
        SCOPED_TRACE(::testing::Message()
                     << "method " << static_cast<int>(c.method) << " lit " << lit << " tilt " << tilt);
        ASSERT_TRUE(a.complete) << a.reason;
        expect_same(a, b);
      }
    }
  }
}

// A same-coloured box is another object, not a piece of the face: the face is still found (it is the
// largest blob here), and beside a larger twin it is found by the tray around it or by the focus on it.
TEST(Distractors, ABoxOfTheCubesColourIsNoPieceOfTheFaceAndTheFocusKeepsTheFace) {
  std::string why;
  auto renderer = test::try_renderer(why);
  if (!renderer) GTEST_SKIP() << why;
  for (const Case& c : kCases) {
    SCOPED_TRACE(::testing::Message() << "method " << static_cast<int>(c.method));
    const CubeScene smaller = scene_with_box(c.look, false, &test::kBodyRgb, 0.2, 0.05, 0.04);
    const render::Camera cam = test::look_at(smaller.world_T_cube.translation(), 0.4, 0.0, 0.0, 0.2);
    CornerDetector d(options_for(c.method, cam));
    const CornerDetection det = detect(d, renderer->render(smaller.scene, cam), cam);
    ASSERT_TRUE(det.complete) << det.reason;
    EXPECT_LT(worst_corner_error_px(det, smaller, cam), 1.0);

    // a twin of 60 mm: the largest blob in view, but the focus (where the face was) picks the cube
    const CubeScene larger = scene_with_box(c.look, false, &test::kBodyRgb, 0.2, 0.05, 0.06);
    const auto img = renderer->render(larger.scene, cam);
    CornerDetector unfocused(options_for(c.method, cam));
    const CornerDetection lost = detect(unfocused, img, cam);
    EXPECT_FALSE(lost.complete && worst_corner_error_px(lost, larger, cam) < 1.0)
        << "without a focus the largest blob is the twin's";
    // nor without a focus when the detector knows the tray's colour: the twin stands on the table
    CornerDetectorOptions with_tray = options_for(c.method, cam);
    with_tray.support_rgb = test::kTrayRgb;
    CornerDetector on_tray(with_tray);
    const CornerDetection found = detect(on_tray, img, cam);
    ASSERT_TRUE(found.complete) << found.reason;
    EXPECT_LT(worst_corner_error_px(found, larger, cam), 1.0);
    CornerTracker tracker;
    tracker.update(det);
    d.set_focus(face_focus(tracker));
    const CornerDetection kept = detect(d, img, cam);
    ASSERT_TRUE(kept.complete) << kept.reason;
    EXPECT_LT(worst_corner_error_px(kept, larger, cam), 1.0);
  }
}

// Only the twin in view, the cube out of it: without the tray's colour the twin is taken for the face; with
// it the twin is refused (it has the table around it), so the search goes on.
TEST(Distractors, ATwinAloneOnTheTableIsNoFaceWhenTheTraysColourIsKnown) {
  std::string why;
  auto renderer = test::try_renderer(why);
  if (!renderer) GTEST_SKIP() << why;
  for (const Case& c : kCases) {
    SCOPED_TRACE(::testing::Message() << "method " << static_cast<int>(c.method));
    const CubeScene s = scene_with_box(c.look, false, &test::kBodyRgb, 0.3, 0.25, test::kCubeEdge);
    const render::Camera cam =
        test::look_at(Eigen::Vector3d(0.3, 0.25, test::kCubeHeight), 0.25, 0.0, 0.0, 0.1);
    const auto img = renderer->render(s.scene, cam);
    CornerDetector blind(options_for(c.method, cam));
    EXPECT_TRUE(detect(blind, img, cam).complete) << "the twin looks like the cube";
    CornerDetectorOptions with_tray = options_for(c.method, cam);
    with_tray.support_rgb = test::kTrayRgb;
    CornerDetector d(with_tray);
    const CornerDetection det = detect(d, img, cam);
    EXPECT_FALSE(det.complete);
    EXPECT_EQ(det.status, FaceStatus::kNotFound);
    EXPECT_NE(std::string(det.reason).find("none on the tray"), std::string::npos) << det.reason;
  }
}

}  // namespace
}  // namespace vsgrasp::perception
