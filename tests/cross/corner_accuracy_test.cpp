// Rows of the corner accuracy table (tests/bench/corner_accuracy), corners against the ground-truth
// projection of the real scene: the goal row (lit with shadows, one-colour cube, read noise σ = 5
// grey levels, blur on) with the model detector — RMS ≤ 0.5 px, max ≤ 2 px, ≥ 95 % of the unoccluded views
// found, no occluded view accepted with a wrong corner; the shading detector without shadows and without
// blur (its share found is below the goal: docs/perception.md). And the noise really reaches the image the
// detector sees.
#include <gtest/gtest.h>

#include <memory>

#include "sim/render/egl_context.h"
#include "tests/bench/corner_accuracy.h"

namespace vsgrasp {
namespace {

std::unique_ptr<render::Renderer> renderer_or_skip() {
  try {
    return render::Renderer::create();
  } catch (const render::EglError&) {
    return nullptr;
  }
}

bench::AccuracyCase lit_sigma5(const char* method, bool shadows, double blur_px) {
  bench::AccuracyCase c;
  c.scenario.scene.lighting = "lit";
  c.scenario.scene.shadows = shadows;
  c.scenario.scene.cube_top_rgb.clear();
  c.scenario.perception.method = method;
  c.scenario.camera.read_noise_e = 5.0 * c.scenario.camera.gain_e_per_dn;
  c.blur_px = blur_px;
  c.poses = 60;
  c.seed = 31;  // the table itself uses seed 9
  return c;
}

TEST(CornerAccuracy, GoalRowLitShadowsSigma5BlurModelMeetsTheGoal) {
  const auto renderer = renderer_or_skip();
  if (!renderer) GTEST_SKIP() << "EGL cannot start on this machine";
  const bench::AccuracyRow r = bench::measure_corner_accuracy(*renderer, lit_sigma5("model", true, 2.0));
  ASSERT_GE(r.unoccluded, 30) << "too few unoccluded views: the pose generator needs fixing";
  EXPECT_GE(r.found_share(), 0.95) << r.found << " of " << r.unoccluded;
  EXPECT_LE(r.rms_px, 0.5);
  EXPECT_LE(r.max_px, 2.0);
  EXPECT_LE(r.occluded_max_px, 2.0) << "an occluded view was accepted with a corner off by "
                                    << r.occluded_max_px;
}

// End to end through a lens: the image distorted by a cheap webcam's barrel lens (k1 = −0.15,
// k2 = 0.02), undistorted with the calibrated coefficients as the episode runner does, the corners
// compared with the ideal pinhole projection.
TEST(CornerAccuracy, ThroughABarrelLensUndistortedModelMeetsTheGoal) {
  const auto renderer = renderer_or_skip();
  if (!renderer) GTEST_SKIP() << "EGL cannot start on this machine";
  bench::AccuracyCase c = lit_sigma5("model", true, 2.0);
  c.scenario.camera.distortion = {-0.15, 0.02, 0.0, 0.0, 0.0};
  const bench::AccuracyRow r = bench::measure_corner_accuracy(*renderer, c);
  ASSERT_GE(r.unoccluded, 30);
  EXPECT_GE(r.found_share(), 0.95) << r.found << " of " << r.unoccluded;
  EXPECT_LE(r.rms_px, 0.5);
  EXPECT_LE(r.max_px, 2.0);
}

TEST(CornerAccuracy, LitNoShadowsShadingSigma5IsSubPixelAndNeverWrong) {
  const auto renderer = renderer_or_skip();
  if (!renderer) GTEST_SKIP() << "EGL cannot start on this machine";
  const bench::AccuracyRow r = bench::measure_corner_accuracy(*renderer, lit_sigma5("shading", false, 0.0));
  ASSERT_GE(r.unoccluded, 30) << "too few unoccluded views: the pose generator needs fixing";
  // the goal is ≥ 95 % found; measured 88–98 % (seed-dependent, docs/perception.md): this is a
  // regression floor below the goal, not the goal
  EXPECT_GE(r.found_share(), 0.80) << r.found << " of " << r.unoccluded;
  EXPECT_LE(r.rms_px, 0.5);
  EXPECT_LE(r.max_px, 2.0);
  EXPECT_LE(r.occluded_max_px, 2.0) << "an occluded view was accepted with a corner off by "
                                    << r.occluded_max_px;
}

TEST(CornerAccuracy, TheNoiseChangesTheImageTheDetectorSees) {
  const auto renderer = renderer_or_skip();
  if (!renderer) GTEST_SKIP() << "EGL cannot start on this machine";
  bench::AccuracyCase c = lit_sigma5("shading", false, 0.0);
  c.poses = 5;
  const bench::AccuracyRow noisy = bench::measure_corner_accuracy(*renderer, c);
  // σ = 5 grey levels moves a byte by ≥ 0.5 grey levels (so that it rounds elsewhere) with p ≈ 0.92
  EXPECT_GT(noisy.image_changed, 0.85);
  c.scenario.camera.read_noise_e = 0;
  const bench::AccuracyRow clean = bench::measure_corner_accuracy(*renderer, c);
  EXPECT_EQ(clean.image_changed, 0.0);
}

}  // namespace
}  // namespace vsgrasp
