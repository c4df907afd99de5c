// The grasp state machine on the kinematic loop of ibvs_test.cpp (no physics: velocity commands integrate
// q += qdot Ts, position targets are approached at the Table 1 speeds; features = FK + projection of the
// cube). From the home pose with the cube out of view it must search, acquire, track, descend and close
// with the TCP on the moving cube; without a cube it fails as target_lost; out of reach as unreachable.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include <optional>

#include "control/grasp_stage.h"
#include "test_scene.h"

namespace vsgrasp::control {
namespace {

constexpr double kTs = 0.02;

/// The partial view a blob detector would report: the projected face polygon clipped to the image
/// (Sutherland-Hodgman), its area centroid; seen when some of it is in the image but not all four corners.
perception::FaceBlob partial_blob(const ArmKinematics& arm, const render::Intrinsics& k,
                                  const CubeModel& cube, const Vector5d& q,
                                  const Eigen::Isometry3d& world_T_top) {
  perception::FaceBlob b;
  const Eigen::Isometry3d camera_T_top = arm.base_T_camera(q).inverse() * world_T_top;
  std::vector<Eigen::Vector2d> poly;
  for (const Eigen::Vector3d& c : top_face_corners(cube)) {
    const Eigen::Vector3d pc = camera_T_top * c;
    if (pc.z() <= 0.01) return b;  // behind the camera: not handled by this little helper
    poly.emplace_back(k.fx * pc.x() / pc.z() + k.cx, k.fy * pc.y() / pc.z() + k.cy);
  }
  int inside = 0;
  for (const auto& p : poly)
    inside += p.x() >= 0 && p.y() >= 0 && p.x() <= k.width - 1 && p.y() <= k.height - 1;
  if (inside == 4) return b;
  // clip against u >= 0, u <= W-1, v >= 0, v <= H-1
  const std::array<std::pair<int, double>, 4> planes{
      {{0, 0.0}, {0, -(k.width - 1.0)}, {1, 0.0}, {1, -(k.height - 1.0)}}};
  for (int e = 0; e < 4; ++e) {
    const int axis = planes[e].first;
    const double sign = e % 2 == 0 ? 1.0 : -1.0;
    const auto value = [&](const Eigen::Vector2d& p) { return sign * p(axis) + planes[e].second; };
    std::vector<Eigen::Vector2d> outp;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d& a = poly[i];
      const Eigen::Vector2d& c = poly[(i + 1) % poly.size()];
      const double fa = value(a), fc = value(c);
      if (fa >= 0) outp.push_back(a);
      if ((fa >= 0) != (fc >= 0)) outp.push_back(a + (c - a) * (fa / (fa - fc)));
    }
    poly = outp;
    if (poly.size() < 3) return b;
  }
  double a2 = 0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& u = poly[i];
    const Eigen::Vector2d& v = poly[(i + 1) % poly.size()];
    const double cr = u.x() * v.y() - u.y() * v.x();
    a2 += cr;
    c += cr * (u + v);
  }
  if (std::abs(a2) < 20.0) return b;  // below a detector's minimum blob area
  b.seen = true;
  b.cut_by_border = true;
  b.centroid_px = c / (3.0 * a2);
  b.area_px = 0.5 * std::abs(a2);
  return b;
}

struct StageRun {
  GraspManoeuvre last = GraspManoeuvre::kSearch;
  GraspFailure failure = GraspFailure::kNone;
  double close_xy_err_m = -1;  // TCP vs true cube centre when the jaws start closing
  double close_z_err_m = -1;   // TCP height vs the wanted grasp height then
  double grasp_time_s = -1;
  double final_track_err_px = -1;
  double median_track_err_px = -1;
  double max_speed_ratio = 0;
  double first_full_view_s = -1;  // the search ended (coarse entered)
  std::vector<GraspManoeuvre> manoeuvres;
  std::vector<double> tcp_to_cube_xy_m;  // per frame
};

/// The stage on a cube whose top face centre is `top_at(t)`.
StageRun run_stage_on(const std::function<Eigen::Vector3d(double)>& top_at, const GraspStageConfig& cfg,
                      double yaw, double seconds, IbvsVariant variant = IbvsVariant::kFeedForward,
                      bool cube_present = true, double gain_per_s = 5.0, bool partial_views = true) {
  const ArmKinematics& arm = test::arm();
  const render::Intrinsics k = test::camera_640x480();
  const CubeModel cube;
  IbvsConfig icfg;
  icfg.variant = variant;
  icfg.gain_per_s = gain_per_s;
  GraspStage stage(arm, k, cube, cfg, icfg);
  Vector5d q;
  q << 0.0, 0.785398163397, -1.570796326795, -0.785398163397, 0.0;  // sim's home pose
  Vector5d qdot = Vector5d::Zero();
  const Vector5d vmax = arm.max_speed_radps();
  StageRun r;
  std::vector<double> errs;
  for (int n = 0; n < static_cast<int>(seconds / kTs); ++n) {
    const double t = n * kTs;
    const Eigen::Vector3d top = top_at(t);
    ControllerInput in;
    in.corners = test::observe(arm, k, cube, q, test::top_pose(top, yaw), t);
    if (partial_views && cube_present)
      in.corners.blob = partial_blob(arm, k, cube, q, test::top_pose(top, yaw));
    if (!cube_present) in.corners.visible.fill(false);
    in.joints = {t, q, qdot};
    const GraspStageOutput out = stage.update(in);
    if (r.manoeuvres.empty() || r.manoeuvres.back() != out.manoeuvre) r.manoeuvres.push_back(out.manoeuvre);
    if (out.manoeuvre != GraspManoeuvre::kSearch && r.first_full_view_s < 0) r.first_full_view_s = t;
    r.tcp_to_cube_xy_m.push_back((arm.base_T_tcp(q).translation().head<2>() - top.head<2>()).norm());
    r.last = out.manoeuvre;
    if (out.failure != GraspFailure::kNone) {
      r.failure = out.failure;
      break;
    }
    if (out.tracking_sample) errs.push_back(out.measured_err_px);
    if (out.manoeuvre == GraspManoeuvre::kClose && r.close_xy_err_m < 0) {
      const Eigen::Vector3d tcp = arm.base_T_tcp(q).translation();
      r.close_xy_err_m = (tcp.head<2>() - top.head<2>()).norm();
      r.close_z_err_m = std::abs(tcp.z() - (top.z() - 0.03 + 0.015));
    }
    // plant: velocity commands integrate, position targets are approached at the speed limits
    Vector5d dq;
    if (out.velocity_mode) {
      dq = out.value * kTs;
    } else {
      dq = (out.value - q).cwiseMax(-vmax * kTs).cwiseMin(vmax * kTs);
    }
    qdot = dq / kTs;
    r.max_speed_ratio = std::max(r.max_speed_ratio, qdot.cwiseAbs().cwiseQuotient(vmax).maxCoeff());
    q += dq;
    if (out.manoeuvre == GraspManoeuvre::kDone) break;
  }
  r.grasp_time_s = stage.grasp_time_s();
  r.final_track_err_px = stage.final_track_err_px();
  if (!errs.empty()) {
    std::sort(errs.begin(), errs.end());
    r.median_track_err_px = errs[errs.size() / 2];
  }
  return r;
}

StageRun run_stage(const Eigen::Vector3d& top0, const Eigen::Vector3d& vel, double yaw, double seconds,
                   IbvsVariant variant = IbvsVariant::kFeedForward, bool cube_present = true,
                   double gain_per_s = 5.0, bool partial_views = true, bool intercept = true) {
  GraspStageConfig cfg;
  cfg.intercept = intercept;
  return run_stage_on([&](double t) { return Eigen::Vector3d(top0 + vel * t); }, cfg, yaw, seconds, variant,
                      cube_present, gain_per_s, partial_views);
}

TEST(GraspStage, InterceptsAFastCubeAndTracksASlowOne) {
  // 100 mm/s along a near-tangential line through the front of the workspace: met by interception, the
  // jaws within their clearance at the close
  const Eigen::Vector3d fast(0.0, 0.10, 0.0);
  const Eigen::Vector3d top0 =
      Eigen::Vector3d(0.42, 0.0, 0.14) - 1.5 * fast;  // in front of the base at 1.5 s
  const auto has = [](const StageRun& r, GraspManoeuvre s) {
    return std::find(r.manoeuvres.begin(), r.manoeuvres.end(), s) != r.manoeuvres.end();
  };
  const StageRun met = run_stage(top0, fast, 0.3, 12.0);
  EXPECT_EQ(met.failure, GraspFailure::kNone) << to_string(met.failure) << " after " << to_string(met.last);
  EXPECT_EQ(met.last, GraspManoeuvre::kDone);
  EXPECT_TRUE(has(met, GraspManoeuvre::kIntercept));
  EXPECT_FALSE(has(met, GraspManoeuvre::kDescendVisual));
  EXPECT_LT(met.close_xy_err_m, 0.004);  // jaws open 60 mm around a 50 mm cube
  EXPECT_LE(met.max_speed_ratio, 1.0 + 1e-9);
  // interception off, or a slow cube: the image-based track and descent as before
  const StageRun off = run_stage(top0, fast, 0.3, 12.0, IbvsVariant::kFeedForward, true, 5.0, true, false);
  EXPECT_FALSE(has(off, GraspManoeuvre::kIntercept));
  const StageRun slow = run_stage(top0, fast / 12.0, 0.3, 30.0);
  EXPECT_FALSE(has(slow, GraspManoeuvre::kIntercept));
  EXPECT_TRUE(has(slow, GraspManoeuvre::kDescendVisual));
  EXPECT_EQ(slow.last, GraspManoeuvre::kDone);
  std::printf("intercepted: grasp at %.2f s, close xy err %.2f mm; tracking only: %s after %s\n",
              met.grasp_time_s, 1e3 * met.close_xy_err_m, to_string(off.failure).c_str(),
              to_string(off.last).c_str());
}

/// The stage on a shuttle along y in front of the base (x = 0.42 m) at speed_mps, turning back at the
/// band's azimuth edges y = +-half_stroke_m, starting at y = 0 moving up.
StageRun run_shuttle(double speed_mps, double half_stroke_m) {
  GraspStageConfig cfg;
  cfg.reach_band = {0.30, 0.60, std::atan2(half_stroke_m, 0.42) * 180.0 / std::numbers::pi};
  cfg.reverses_at_reach_edge = true;
  const auto shuttle = [=](double t) {
    const double w =
        std::fmod(speed_mps * t + half_stroke_m, 4 * half_stroke_m);  // a triangle wave, from 0 up
    return Eigen::Vector3d(0.42, (w <= 2 * half_stroke_m ? w : 4 * half_stroke_m - w) - half_stroke_m, 0.14);
  };
  return run_stage_on(shuttle, cfg, 0.3, 12.0);
}

TEST(GraspStage, InterceptsAFastShuttleAcrossItsTurns) {
  // 100 mm/s, turning at y = +-6 cm: strokes of 1.2 s, shorter than search, approach and descent together.
  // The views after a turn start a new track moving back, and the jaws close within their clearance.
  // 200 mm/s with strokes of 1.2 s (+-12 cm): the hand moves fast while it closes in, and its aim must
  // neither lag (the face from the measured corners; the servo's image-plane filter trails a fast camera)
  // nor swing about the cube (the TCP's lag integrated, not fed back whole each frame)
  for (const auto& [speed, half] : {std::pair{0.10, 0.06}, std::pair{0.20, 0.12}}) {
    const StageRun met = run_shuttle(speed, half);
    const std::string what = std::to_string(speed) + " m/s";
    EXPECT_EQ(met.failure, GraspFailure::kNone)
        << what << to_string(met.failure) << " after " << to_string(met.last);
    EXPECT_EQ(met.last, GraspManoeuvre::kDone) << what << " ended in " << to_string(met.last);
    EXPECT_NE(std::find(met.manoeuvres.begin(), met.manoeuvres.end(), GraspManoeuvre::kIntercept),
              met.manoeuvres.end());
    EXPECT_LT(met.close_xy_err_m, 0.004) << what;
    std::printf("shuttle at %s: grasp at %.2f s, close xy err %.2f mm\n", what.c_str(), met.grasp_time_s,
                1e3 * met.close_xy_err_m);
  }
}

TEST(GraspStage, SearchesTracksDescendsAndClosesOnAMovingCube) {
  // cube 30 deg to the side (out of view from the home pose), moving at 10 mm/s
  const double az = 0.5;
  const Eigen::Vector3d top0(0.47 * std::cos(az), 0.47 * std::sin(az), 0.14);
  const Eigen::Vector3d vel = 0.010 * Eigen::Vector3d(std::cos(2.0), std::sin(2.0), 0);
  for (const auto variant :
       {IbvsVariant::kFeedForward, IbvsVariant::kPlain, IbvsVariant::kKalmanPrediction}) {
    // the proportional variants lag by ~|s_dot|/lambda (4.6 px at lambda = 5/s): they need lambda = 10/s to
    // get under align_err_px = 3 px and start the descent; feed-forward has no lag
    const double gain = variant == IbvsVariant::kFeedForward ? 5.0 : 10.0;
    const StageRun r = run_stage(top0, vel, 0.3, 30.0, variant, true, gain);
    const std::string what = to_string(variant);
    EXPECT_EQ(r.failure, GraspFailure::kNone)
        << what << " " << to_string(r.failure) << " after " << to_string(r.last);
    EXPECT_EQ(r.last, GraspManoeuvre::kDone) << what;
    ASSERT_GE(r.manoeuvres.size(), 8u) << what;
    EXPECT_EQ(r.manoeuvres[0], GraspManoeuvre::kSearch) << what;  // the face is not in view at home
    EXPECT_GT(r.grasp_time_s, 0) << what;
    EXPECT_GE(r.close_xy_err_m, 0) << what;
    EXPECT_LT(r.close_xy_err_m, 0.004) << what;  // jaws open 60 mm around a 50 mm cube: +-5 mm to spare
    EXPECT_LT(r.close_z_err_m, 0.003) << what;
    EXPECT_LT(r.final_track_err_px, 3.0) << what;
    EXPECT_LE(r.max_speed_ratio, 1.0 + 1e-9) << what;
    std::printf(
        "%s: grasp at %.2f s, close xy err %.2f mm, z err %.2f mm, final track err %.2f px, median "
        "%.2f px\n",
        what.c_str(), r.grasp_time_s, 1e3 * r.close_xy_err_m, 1e3 * r.close_z_err_m, r.final_track_err_px,
        r.median_track_err_px);
  }
}

// A blob cut by the border, no corners: the search's position target is the pre-grasp over the point the
// blob centroid's ray meets on the expected face plane (checked against FK of the commanded joints), so a
// blob on the right of the image and one on the left send the TCP to opposite sides of the view.
TEST(GraspStage, APartialViewSteersTowardTheBlob) {
  const ArmKinematics& arm = test::arm();
  const render::Intrinsics k = test::camera_640x480();
  const CubeModel cube;
  GraspStageConfig cfg;
  Vector5d q;
  q << 0.0, 0.785398163397, -1.570796326795, -0.785398163397, 0.0;  // sim's home pose
  std::array<Eigen::Vector3d, 2> tcp;
  for (int side = 0; side < 2; ++side) {
    GraspStage stage(arm, k, cube, cfg, IbvsConfig{});
    ControllerInput in;
    in.joints = {0.0, q, Vector5d::Zero()};
    in.corners.blob.seen = true;
    in.corners.blob.cut_by_border = true;
    in.corners.blob.centroid_px = Eigen::Vector2d(side == 0 ? 620.0 : 20.0, 300.0);
    const GraspStageOutput out = stage.update(in);
    EXPECT_EQ(out.manoeuvre, GraspManoeuvre::kSearch);
    EXPECT_EQ(out.failure, GraspFailure::kNone);
    ASSERT_FALSE(out.velocity_mode);
    tcp[side] = arm.base_T_tcp(out.value).translation();
    const Eigen::Vector3d p = point_on_plane(arm.base_T_camera(q), k, in.corners.blob.centroid_px, 0.14);
    ASSERT_TRUE(p.allFinite());
    const double r = std::clamp(p.head<2>().norm(), cfg.search_min_radius_m, cfg.search_max_radius_m);
    const Eigen::Vector2d want = p.head<2>().normalized() * r;
    EXPECT_LT((tcp[side].head<2>() - want).norm(), 1e-3) << side;
    EXPECT_NEAR(tcp[side].z(), cfg.search_face_z_m + cfg.approach_height_m, 1e-3) << side;
  }
  // right of the image = -y side of the camera's view, left = +y (camera looks outward along +x at home)
  const Eigen::Vector3d right = arm.base_T_camera(q).linear().col(0);  // image u axis in the base frame
  EXPECT_GT((tcp[0] - tcp[1]).dot(right), 0.05);
  // without any blob the first frame goes to the survey pose (radius search_radius_m, search_height_m)
  GraspStage stage(arm, k, cube, cfg, IbvsConfig{});
  ControllerInput in;
  in.joints = {0.0, q, Vector5d::Zero()};
  const GraspStageOutput out = stage.update(in);
  const Eigen::Vector3d survey = arm.base_T_tcp(out.value).translation();
  EXPECT_NEAR(survey.head<2>().norm(), cfg.search_radius_m, 1e-3);
  EXPECT_NEAR(survey.z(), cfg.search_height_m, 1e-3);
}

TEST(GraspStage, NoCubeIsTargetLostAndAnUnreachableCubeIsUnreachable) {
  const StageRun none =
      run_stage({0.47, 0.0, 0.14}, Eigen::Vector3d::Zero(), 0.0, 30.0, IbvsVariant::kFeedForward, false);
  EXPECT_EQ(none.failure, GraspFailure::kTargetLost);
  EXPECT_EQ(none.last, GraspManoeuvre::kSearch);
  // a cube running away outward at 50 mm/s leaves the top-down reach
  const StageRun away = run_stage({0.50, 0.0, 0.14}, Eigen::Vector3d(0.05, 0, 0), 0.0, 30.0);
  EXPECT_TRUE(away.failure == GraspFailure::kUnreachable || away.failure == GraspFailure::kJointLimit ||
              away.failure == GraspFailure::kTargetLost)
      << to_string(away.failure);
  EXPECT_NE(away.last, GraspManoeuvre::kDone);
}

TEST(GraspStage, BadConfigThrows) {
  GraspStageConfig c;
  c.visual_min_height_m = 0.2;  // above the approach height
  EXPECT_THROW(validate(c), std::invalid_argument);
  c = GraspStageConfig{};
  c.align_frames = 0;
  EXPECT_THROW(validate(c), std::invalid_argument);
}

}  // namespace
}  // namespace vsgrasp::control
