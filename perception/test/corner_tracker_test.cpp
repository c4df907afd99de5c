// Corner identities: synthetic renumbering cases, and a rendered cube turning 360° about its vertical axis.
#include <gtest/gtest.h>

#include "perception/corner_detector.h"
#include "perception/corner_tracker.h"
#include "perception/test/corner_test_scene.h"

namespace vsgrasp::perception {
namespace {

CornerDetection complete_detection(const std::array<Eigen::Vector2d, 4>& px) {
  CornerDetection d;
  d.px = px;
  d.visible = {true, true, true, true};
  d.confidence = {1, 1, 1, 1};
  d.complete = true;
  d.status = FaceStatus::kFound;
  return d;
}

std::array<Eigen::Vector2d, 4> square(double cx, double cy, double half, double angle) {
  std::array<Eigen::Vector2d, 4> q;
  for (int k = 0; k < 4; ++k)
    q[k] = Eigen::Vector2d(cx, cy) +
           half * Eigen::Vector2d(std::cos(angle + k * M_PI / 2), std::sin(angle + k * M_PI / 2));
  return q;
}

TEST(CornerTracker, UndoesCyclicRenumbering) {
  CornerTracker tracker;
  const auto q = square(100, 100, 30, 0.1);
  const CornerDetection first = tracker.update(complete_detection(q));
  for (int k = 0; k < 4; ++k) EXPECT_EQ(first.px[k], q[k]);  // canonical: the detector's order
  // the same corners, listed from another start, slightly moved
  std::array<Eigen::Vector2d, 4> shifted;
  for (int k = 0; k < 4; ++k) shifted[k] = q[(k + 3) % 4] + Eigen::Vector2d(1, -1);
  const CornerDetection second = tracker.update(complete_detection(shifted));
  for (int k = 0; k < 4; ++k) EXPECT_NEAR((second.px[k] - q[k]).norm(), std::sqrt(2.0), 1e-12);
  EXPECT_EQ(tracker.last_shift(), 1);
}

TEST(CornerTracker, UsesPredictionAndForgetsAfterLongLoss) {
  CornerTrackerOptions o;
  o.max_lost_frames = 3;
  CornerTracker tracker(o);
  tracker.update(complete_detection(square(100, 100, 30, 0.0)));
  // a prediction by identity (say the face moved 50 px right and turned 30°) decides the numbering
  const auto predicted = square(150, 100, 30, 0.52);
  std::array<Eigen::Vector2d, 4> det;
  for (int k = 0; k < 4; ++k) det[k] = predicted[(k + 2) % 4];
  const CornerDetection out = tracker.update(complete_detection(det), predicted);
  for (int k = 0; k < 4; ++k) EXPECT_LT((out.px[k] - predicted[k]).norm(), 1e-12);
  // incomplete frames pass through and count as lost; past the limit the identities are reset
  CornerDetection lost;
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(tracker.update(lost).complete);
  EXPECT_TRUE(tracker.has_reference());
  tracker.update(lost);
  EXPECT_FALSE(tracker.has_reference());
}

// A cube turning a full turn in 5° steps in the view of a tilted camera keeps every corner's index.
TEST(CornerTracker, RenderedCubeTurning360KeepsIdentities) {
  std::string why;
  auto r = test::try_renderer(why);
  if (!r) GTEST_SKIP() << "EGL cannot start on this machine: " << why;
  CornerDetectorOptions o;
  o.face_rgb = test::kTopRgb;
  CornerDetector detector(o);
  CornerTracker tracker;
  const render::Camera cam = test::look_at({0.01, 0.0, 0.05}, 0.3, 0.3, 0.7, 0.4);
  std::array<int, 4> identity{-1, -1, -1, -1};  // tracker index → physical corner, fixed at frame 0
  int detector_order_changes = 0, prev_first = -1;
  for (int step = 0; step <= 72; ++step) {
    const double yaw = step * 5.0 * M_PI / 180.0;
    const test::CubeScene s = test::make_cube_scene(0.0, 0.0, yaw);
    const CornerDetection raw =
        detector.detect(test::view_of(r->render(s.scene, cam, render::RenderOutputs::kRgb)));
    ASSERT_TRUE(raw.complete) << "step " << step << ": " << to_string(raw.status);
    const CornerDetection tracked = tracker.update(raw);
    const auto corners = s.top_corners_w();
    std::array<Eigen::Vector2d, 4> truth;
    for (int k = 0; k < 4; ++k) truth[k] = test::project_px(cam, corners[k]);
    // which physical corner does each index sit on?
    for (int k = 0; k < 4; ++k) {
      int nearest = 0;
      for (int j = 1; j < 4; ++j)
        if ((truth[j] - tracked.px[k]).norm() < (truth[nearest] - tracked.px[k]).norm()) nearest = j;
      EXPECT_LT((truth[nearest] - tracked.px[k]).norm(), 1.0);
      if (step == 0) identity[k] = nearest;
      EXPECT_EQ(nearest, identity[k]) << "step " << step << " (yaw " << step * 5 << " deg): index " << k
                                      << " moved to another physical corner";
    }
    // the raw detector order does change over a turn (that is what the tracker is for)
    int first = 0;
    for (int j = 1; j < 4; ++j)
      if ((truth[j] - raw.px[0]).norm() < (truth[first] - raw.px[0]).norm()) first = j;
    if (prev_first >= 0 && first != prev_first) ++detector_order_changes;
    prev_first = first;
  }
  EXPECT_GE(detector_order_changes, 3);
}

}  // namespace
}  // namespace vsgrasp::perception
