// The search sweep (search_sweep.h) on the RV-M2 model with a stand-in IK: the survey pose sweeps the
// waist within centre +- amplitude at its peak rate, pulls its radius in where the arm cannot reach,
// steers over a blob's point on the face plane, keeps it for blob_hold_s and then sweeps on from its
// azimuth.
#include "control/search_sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_scene.h"

namespace vsgrasp::control {
namespace {

constexpr double kTs = 0.02;
constexpr double kPi = std::numbers::pi;

IkResult ok_ik() {
  IkResult r;
  r.status = IkStatus::kOk;
  return r;
}

/// Reachable within `max_radius_m` of the J1 axis.
SearchSweep::YawIk within(double max_radius_m) {
  return [max_radius_m](const Eigen::Vector3d& tcp, double) {
    return tcp.head<2>().norm() <= max_radius_m + 1e-9 ? ok_ik() : IkResult{};
  };
}

double azimuth(const Eigen::Vector3d& p) { return std::atan2(p.y(), p.x()); }

/// The joints of the top-down pose over (0.45, 0) at the survey height.
Vector5d survey_q() {
  const IkResult r = TopDownIk(test::arm()).solve(Eigen::Vector3d(0.45, 0.0, 0.32), kPi / 2);
  EXPECT_TRUE(r.ok()) << r.message;
  return r.q_rad;
}

/// The pixel where the camera at q sees the base-frame point p.
perception::FaceBlob blob_at(const Vector5d& q, const Eigen::Vector3d& p) {
  const PinholeIntrinsics k = test::camera_640x480();
  const Eigen::Vector3d c = test::arm().base_T_camera(q).inverse() * p;
  perception::FaceBlob b;
  b.seen = true;
  b.centroid_px = Eigen::Vector2d(k.fx * c.x() / c.z() + k.cx, k.fy * c.y() / c.z() + k.cy);
  return b;
}

TEST(SearchSweep, TheSurveySweepsWithinItsAmplitudeAtItsPeakRate) {
  SearchSweepConfig c;  // centre 0, +-40 deg, 60 deg/s peak
  SearchSweep sweep(test::arm(), test::camera_640x480(), c);
  const Vector5d q = survey_q();
  double lo = 1e9, hi = -1e9, peak_rate = 0, last_az = 0;
  for (int i = 0; i < 300; ++i) {
    const SearchSweep::Target s = sweep.frame(i * kTs, q, {}, std::nullopt, 0.0, within(1.0));
    ASSERT_TRUE(s.ik.ok());
    const double az = azimuth(s.tcp_m);
    EXPECT_NEAR(s.tcp_m.head<2>().norm(), c.radius_m, 1e-12);
    EXPECT_DOUBLE_EQ(s.tcp_m.z(), c.height_m);
    EXPECT_NEAR(s.jaw_yaw_rad, az + kPi / 2, 1e-12);
    lo = std::min(lo, az);
    hi = std::max(hi, az);
    if (i > 0) peak_rate = std::max(peak_rate, std::abs(az - last_az) / kTs);
    last_az = az;
  }
  const double a = c.sweep_deg * kPi / 180;
  EXPECT_NEAR(lo, -a, 1e-3);
  EXPECT_NEAR(hi, a, 1e-3);
  EXPECT_NEAR(peak_rate, c.sweep_degps * kPi / 180, 0.01 * c.sweep_degps * kPi / 180);
}

TEST(SearchSweep, TheSurveyRadiusIsPulledInWhereTheArmCannotReach) {
  SearchSweepConfig c;
  SearchSweep sweep(test::arm(), test::camera_640x480(), c);
  const SearchSweep::Target in = sweep.frame(0.0, survey_q(), {}, std::nullopt, 0.0, within(0.455));
  ASSERT_TRUE(in.ik.ok());
  EXPECT_NEAR(in.tcp_m.head<2>().norm(), 0.45, 1e-9);  // 1 cm steps from 0.50 m
  const SearchSweep::Target none = sweep.frame(kTs, survey_q(), {}, std::nullopt, 0.0, within(0.1));
  EXPECT_FALSE(none.ik.ok());
  EXPECT_GE(none.tcp_m.head<2>().norm(), c.min_radius_m - 1e-9);  // not below the band
}

TEST(SearchSweep, ABlobSteersOverItsPointOnTheFacePlane) {
  SearchSweepConfig c;
  SearchSweep sweep(test::arm(), test::camera_640x480(), c);
  const Vector5d q = survey_q();
  const Eigen::Vector3d on_face(0.42, 0.08, 0.15);  // a known face plane height (a full view before)
  const perception::FaceBlob blob = blob_at(q, on_face);
  const Eigen::Vector3d want(on_face.x(), on_face.y(), on_face.z() + c.approach_height_m);
  EXPECT_NEAR((sweep.blob_target(blob, q, on_face.z()) - want).norm(), 0.0, 1e-9);
  const SearchSweep::Target s = sweep.frame(0.0, q, blob, on_face.z(), 0.0, within(1.0));
  ASSERT_TRUE(s.ik.ok());
  EXPECT_NEAR((s.tcp_m - want).norm(), 0.0, 1e-9);
  EXPECT_NEAR(s.jaw_yaw_rad, azimuth(want) + kPi / 2, 1e-12);
  // a point beyond the band is clamped to its outer radius
  const Eigen::Vector3d far = sweep.blob_target(blob_at(q, Eigen::Vector3d(0.62, 0.0, 0.15)), q, 0.15);
  EXPECT_NEAR(far.head<2>().norm(), c.max_radius_m, 1e-9);
}

TEST(SearchSweep, AfterTheBlobIsGoneItIsKeptThenTheSweepGoesOnFromItsAzimuth) {
  SearchSweepConfig c;  // blob kept 0.5 s
  SearchSweep sweep(test::arm(), test::camera_640x480(), c);
  const Vector5d q = survey_q();
  const Eigen::Vector3d on_face(0.45, 0.10, c.face_z_m);
  const SearchSweep::Target first = sweep.frame(0.0, q, blob_at(q, on_face), std::nullopt, 0.0, within(1.0));
  const SearchSweep::Target kept = sweep.frame(0.5, q, {}, std::nullopt, 0.0, within(1.0));
  EXPECT_NEAR((kept.tcp_m - first.tcp_m).norm(), 0.0, 1e-12);
  const SearchSweep::Target resumed = sweep.frame(0.52, q, {}, std::nullopt, 0.0, within(1.0));
  EXPECT_NEAR(azimuth(resumed.tcp_m), azimuth(on_face), 1e-9);
  EXPECT_DOUBLE_EQ(resumed.tcp_m.z(), c.height_m);
  const SearchSweep::Target on = sweep.frame(0.54, q, {}, std::nullopt, 0.0, within(1.0));
  EXPECT_GT(azimuth(on.tcp_m), azimuth(resumed.tcp_m));  // on toward the blob's side (+)
}

TEST(SearchSweep, AnUnreachableBlobTargetIsNotTaken) {
  SearchSweepConfig c;
  SearchSweep sweep(test::arm(), test::camera_640x480(), c);
  const Vector5d q = survey_q();
  const auto only_survey = [&](const Eigen::Vector3d& tcp, double) {
    return std::abs(tcp.z() - c.height_m) < 1e-12 ? ok_ik() : IkResult{};
  };
  const SearchSweep::Target s = sweep.frame(0.0, q, blob_at(q, Eigen::Vector3d(0.45, 0.10, c.face_z_m)),
                                            std::nullopt, 0.0, only_survey);
  ASSERT_TRUE(s.ik.ok());
  EXPECT_DOUBLE_EQ(s.tcp_m.z(), c.height_m);  // the survey pose
}

TEST(SearchSweep, ARestartChoosesTheSweepsStartAgain) {
  SearchSweepConfig c;
  SearchSweep sweep(test::arm(), test::camera_640x480(), c);
  const Vector5d q = survey_q();
  const SearchSweep::Target start = sweep.frame(0.0, q, {}, std::nullopt, 0.0, within(1.0));
  for (int i = 1; i < 20; ++i) sweep.frame(i * kTs, q, {}, std::nullopt, 0.0, within(1.0));
  sweep.restart();
  const SearchSweep::Target again = sweep.frame(5.0, q, {}, std::nullopt, 0.0, within(1.0));
  EXPECT_NEAR(azimuth(again.tcp_m), azimuth(start.tcp_m), 1e-12);
}

}  // namespace
}  // namespace vsgrasp::control
