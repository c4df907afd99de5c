// The face track (face_track.h) on synthetic full views: the line fit recovers a straight motion exactly,
// counts the views on which the cube is surely fast, forgets samples older than its window, folds the
// prediction back at a shuttle's end stops and restarts the track after a turn it predicted.
#include "control/face_track.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace vsgrasp::control {
namespace {

constexpr double kTs = 0.02;
constexpr double kTopZ = 0.14;

/// A full view of a 40 mm face centred at c, turned by yaw.
FaceEstimate view(const Eigen::Vector2d& c, double yaw = 0.0) {
  FaceEstimate f;
  f.valid = true;
  f.top_z_m = kTopZ;
  f.centre_m = Eigen::Vector3d(c.x(), c.y(), kTopZ);
  const Eigen::Rotation2Dd r(yaw);
  const std::array<Eigen::Vector2d, kNumCorners> local{
      {{-0.02, -0.02}, {0.02, -0.02}, {0.02, 0.02}, {-0.02, 0.02}}};
  for (int i = 0; i < kNumCorners; ++i) {
    const Eigen::Vector2d p = c + r * local[i];
    f.corners_m[i] = Eigen::Vector3d(p.x(), p.y(), kTopZ);
  }
  return f;
}

/// Views of a cube moving from p0 at velocity v, frames [first, last).
void feed(FaceTrack& track, const Eigen::Vector2d& p0, const Eigen::Vector2d& v, int first, int last) {
  for (int i = first; i < last; ++i) track.observe(i * kTs, view(p0 + v * (i * kTs)));
}

ReachBand band() {
  ReachBand b;
  b.min_radius_m = 0.35;
  b.max_radius_m = 0.55;
  return b;
}

TEST(FaceTrack, LineFitRecoversAStraightMotion) {
  FaceTrack track({});
  const Eigen::Vector2d p0(0.45, 0.05), v(0.10, -0.05);
  feed(track, p0, v, 0, 30);
  const double t = 29 * kTs;
  EXPECT_TRUE(track.seen());
  EXPECT_DOUBLE_EQ(track.last_view_s(), t);
  EXPECT_DOUBLE_EQ(track.top_z_m(), kTopZ);
  EXPECT_NEAR((track.velocity_mps().head<2>() - v).norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(track.velocity_mps().z(), 0.0);
  EXPECT_LT(track.centre_sigma_m(), 1e-9);
  EXPECT_LT(track.velocity_sigma_mps(), 1e-9);
  const Eigen::Vector3d later = track.predicted_centre(t + 0.5);
  EXPECT_NEAR((later.head<2>() - (p0 + v * (t + 0.5))).norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(later.z(), kTopZ);
  // fitted from the sixth view on (0.1 s of samples), every one of them surely above 75 mm/s
  EXPECT_EQ(track.fast_views(), 30 - 5);
}

TEST(FaceTrack, NoisyViewsGiveTheFitAnUncertainty) {
  FaceTrack track({});
  for (int i = 0; i < 20; ++i)
    track.observe(i * kTs, view(Eigen::Vector2d(0.45 + 0.05 * i * kTs + (i % 2 ? 0.002 : -0.002), 0.0)));
  EXPECT_GT(track.centre_sigma_m(), 1e-4);
  EXPECT_GT(track.velocity_sigma_mps(), 1e-3);
}

TEST(FaceTrack, ASlowCubeIsNotFast) {
  FaceTrack track({});
  feed(track, Eigen::Vector2d(0.45, 0.0), Eigen::Vector2d(0.02, 0.0), 0, 30);
  EXPECT_EQ(track.fast_views(), 0);
}

TEST(FaceTrack, AnInvalidEstimateIsIgnored) {
  FaceTrack track({});
  EXPECT_FALSE(track.observe(0.0, FaceEstimate{}));
  EXPECT_FALSE(track.seen());
  EXPECT_TRUE(std::isnan(track.last_view_s()));
}

TEST(FaceTrack, TheEdgeYawFollowsTheFaceModuloItsSymmetry) {
  for (double yaw : {0.0, 0.3, -0.6, 1.2}) {
    FaceTrack track({});
    ASSERT_TRUE(track.observe(0.0, view(Eigen::Vector2d(0.45, 0.0), yaw)));
    const double d = std::remainder(track.edge_yaw_rad() - yaw, std::numbers::pi / 2);
    EXPECT_NEAR(d, 0.0, 1e-12) << "yaw " << yaw;
  }
}

TEST(FaceTrack, TheFitForgetsSamplesOlderThanItsWindow) {
  FaceTrack track({});
  const Eigen::Vector2d p0(0.45, 0.0), v1(0.05, 0.0), v2(0.0, 0.08);
  feed(track, p0, v1, 0, 50);
  const Eigen::Vector2d p1 = p0 + v1 * (49 * kTs) - v2 * (49 * kTs);  // continue from there with v2
  feed(track, p1, v2, 50, 50 + 16);  // 0.32 s of the new motion: the window holds none of the old
  EXPECT_NEAR((track.velocity_mps().head<2>() - v2).norm(), 0.0, 1e-9);
}

TEST(FaceTrack, AShuttlePredictionFoldsBackAtTheBandsEdge) {
  FaceTrackConfig c;
  c.reach_band = band();
  c.reverses_at_reach_edge = true;
  FaceTrack track(c);
  feed(track, Eigen::Vector2d(0.40, 0.0), Eigen::Vector2d(0.10, 0.0), 0, 20);
  const double t = 19 * kTs;  // at x = 0.438, 0.112 m from the outer edge
  EXPECT_NEAR(track.predicted_centre(t + 2.0).x(), 0.55 - (0.20 - 0.112), 1e-6);
  EXPECT_NEAR(track.predicted_centre(t + 0.5).x(), 0.488, 1e-9);
  EXPECT_FALSE(track.turned_since_last_view(t + 0.5));  // still moving out
  EXPECT_TRUE(track.turned_since_last_view(t + 2.0));   // on its way back
}

// views until 1 s at 0.1 m/s toward the outer edge (0.55 m), then none until 2 s, when the cube is back
// at 0.50 m moving inward
FaceTrack turn_across_a_gap(bool split) {
  FaceTrackConfig c;
  c.reach_band = band();
  c.reverses_at_reach_edge = true;
  c.split_at_turns = split;
  FaceTrack track(c);
  feed(track, Eigen::Vector2d(0.40, 0.0), Eigen::Vector2d(0.10, 0.0), 0, 51);
  track.observe(2.0, view(Eigen::Vector2d(0.50, 0.0)));
  return track;
}

TEST(FaceTrack, AFastShuttlesTrackRestartsAfterAPredictedTurn) {
  const FaceTrack split = turn_across_a_gap(true);
  EXPECT_NEAR(split.velocity_mps().x(), -0.10, 1e-9);  // reversed, kept until the new track is fitted
  EXPECT_GT(split.fast_views(), 0);                    // kept while the new track fills
  EXPECT_NEAR(split.predicted_centre(2.1).x(), 0.49, 1e-9);
  const FaceTrack kept = turn_across_a_gap(false);
  EXPECT_NEAR(kept.velocity_mps().x(), 0.10, 1e-9);
}

}  // namespace
}  // namespace vsgrasp::control
