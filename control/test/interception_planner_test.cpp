// The interception planner (interception_planner.h) on a face track of a straight motion and a stand-in
// IK: it asks for interception after ten surely fast views, meets the cube no earlier than the descent or
// the slowest joint (at half speed) allows, finds no meeting out of reach, and aims over the predicted
// position with a lag integral that only runs near the cube and stays within 10 mm.
#include "control/interception_planner.h"

#include <gtest/gtest.h>

namespace vsgrasp::control {
namespace {

constexpr double kTs = 0.02;
constexpr double kTopZ = 0.14;

FaceEstimate view(const Eigen::Vector2d& c) {
  FaceEstimate f;
  f.valid = true;
  f.top_z_m = kTopZ;
  f.centre_m = Eigen::Vector3d(c.x(), c.y(), kTopZ);
  const std::array<Eigen::Vector2d, kNumCorners> local{
      {{-0.02, -0.02}, {0.02, -0.02}, {0.02, 0.02}, {-0.02, 0.02}}};
  for (int i = 0; i < kNumCorners; ++i)
    f.corners_m[i] = Eigen::Vector3d(c.x(), c.y(), kTopZ) + Eigen::Vector3d(local[i].x(), local[i].y(), 0);
  return f;
}

/// `frames` views of a cube moving from (0.45, 0) at vx along x.
FaceTrack moving_track(double vx, int frames) {
  FaceTrack track({});
  for (int i = 0; i < frames; ++i) track.observe(i * kTs, view(Eigen::Vector2d(0.45 + vx * i * kTs, 0.0)));
  return track;
}

Vector5d speeds() { return Vector5d::Constant(1.0); }  // rad/s; the planner assumes half

IkResult reachable(const Vector5d& q) {
  IkResult r;
  r.status = IkStatus::kOk;
  r.q_rad = q;
  return r;
}

TEST(InterceptionPlanner, WantsInterceptionAfterTenSurelyFastViews) {
  const InterceptionPlanner planner({}, speeds());
  // fitted from the sixth view: 9 fast views after 14, 10 after 15
  EXPECT_FALSE(planner.wants_interception(moving_track(0.2, 14), true));
  EXPECT_TRUE(planner.wants_interception(moving_track(0.2, 15), true));
  EXPECT_FALSE(planner.wants_interception(moving_track(0.2, 15), false));  // no full view this frame
  EXPECT_FALSE(planner.wants_interception(moving_track(0.05, 40), true));  // slower than 75 mm/s
  const InterceptionPlanner off({false, 0.15}, speeds());
  EXPECT_FALSE(off.wants_interception(moving_track(0.2, 40), true));
}

TEST(InterceptionPlanner, TheMeetingWaitsForTheDescent) {
  const InterceptionPlanner planner({true, 0.15}, speeds());
  const FaceTrack track = moving_track(0.2, 20);
  const double t = 19 * kTs, grasp_z = 0.135;
  const Vector5d q = Vector5d::Zero();
  const Eigen::Vector3d tcp(0.5, 0.0, grasp_z + 0.10);  // 0.10 m above the grasp: 0.667 s of descent
  const Meeting m =
      planner.plan_meeting(track, t, q, tcp, grasp_z, [&](const Eigen::Vector3d&) { return reachable(q); });
  ASSERT_TRUE(m.found);
  EXPECT_NEAR(m.t_s - t, 0.68, 1e-9);  // the first 20 ms step after 0.667 s
  const Eigen::Vector3d c = track.predicted_centre(m.t_s);
  EXPECT_NEAR((m.point_m - Eigen::Vector3d(c.x(), c.y(), grasp_z)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(m.sigma_m, track.centre_sigma_m() + track.velocity_sigma_mps() * (m.t_s - t), 1e-12);
}

TEST(InterceptionPlanner, TheMeetingWaitsForTheSlowestJointAtHalfSpeed) {
  const InterceptionPlanner planner({true, 0.15}, speeds());
  const FaceTrack track = moving_track(0.2, 20);
  const double t = 19 * kTs, grasp_z = 0.135;
  const Vector5d q = Vector5d::Zero();
  Vector5d far = q;
  far(1) = -0.5;  // 0.5 rad at 0.5 rad/s: 1 s
  const Meeting m = planner.plan_meeting(track, t, q, Eigen::Vector3d(0.5, 0, grasp_z), grasp_z,
                                         [&](const Eigen::Vector3d&) { return reachable(far); });
  ASSERT_TRUE(m.found);
  EXPECT_NEAR(m.t_s - t, 1.0, 0.02 + 1e-9);
  EXPECT_GE(m.t_s - t, 1.0 - 1e-9);
}

TEST(InterceptionPlanner, NoMeetingOutOfReach) {
  const InterceptionPlanner planner({true, 0.15}, speeds());
  const Meeting m =
      planner.plan_meeting(moving_track(0.2, 20), 0.38, Vector5d::Zero(), Eigen::Vector3d(0.5, 0, 0.2), 0.135,
                           [](const Eigen::Vector3d&) { return IkResult{}; });
  EXPECT_FALSE(m.found);
}

TEST(InterceptionPlanner, TheAimIntegratesTheLagNearTheCubeOnlyAndWithinTenMillimetres) {
  InterceptionPlanner planner({true, 0.15}, speeds());
  const FaceTrack track = moving_track(0.2, 20);
  const double t = 19 * kTs;
  const Eigen::Vector3d now = track.predicted_centre(t);
  const Eigen::Vector2d ahead = track.predicted_centre(t + kTs).head<2>();
  // 5 cm away: no integral, the predicted position one frame ahead
  const Eigen::Vector2d far_tcp = now.head<2>() - Eigen::Vector2d(0.05, 0);
  EXPECT_NEAR((planner.aim(track, t, kTs, far_tcp, now) - ahead).norm(), 0.0, 1e-15);
  // 1 cm behind: half the lag per frame, bounded to 10 mm
  const Eigen::Vector2d near_tcp = now.head<2>() - Eigen::Vector2d(0.01, 0);
  EXPECT_NEAR((planner.aim(track, t, kTs, near_tcp, now) - ahead).x(), 0.005, 1e-12);
  for (int i = 0; i < 10; ++i) planner.aim(track, t, kTs, near_tcp, now);
  EXPECT_NEAR((planner.aim(track, t, kTs, near_tcp, now) - ahead).norm(), 0.01, 1e-12);
  planner.reset_aim();
  EXPECT_NEAR((planner.aim(track, t, kTs, far_tcp, now) - ahead).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace vsgrasp::control
