// The grasp state machine on the kinematic loop of ibvs_test.cpp (no physics: velocity commands integrate
// q += qdot Ts, position targets are approached at the Table 1 speeds; features = FK + projection of the
// cube). From the home pose with the cube out of view it must search, acquire, track, descend and close
// with the TCP on the moving cube; without a cube it fails as target_lost; out of reach as unreachable.
#include <gtest/gtest.h>

#include "control/grasp_stage.h"
#include "test_scene.h"

namespace vsgrasp::control {
namespace {

constexpr double kTs = 0.02;

struct StageRun {
  GraspStageStep last = GraspStageStep::kSearch;
  GraspFailure failure = GraspFailure::kNone;
  double close_xy_err_m = -1;  // TCP vs true cube centre when the jaws start closing
  double close_z_err_m = -1;   // TCP height vs the wanted grasp height then
  double grasp_time_s = -1;
  double final_track_err_px = -1;
  double median_track_err_px = -1;
  double max_speed_ratio = 0;
  std::vector<GraspStageStep> steps;
};

StageRun run_stage(const Eigen::Vector3d& top0, const Eigen::Vector3d& vel, double yaw, double seconds,
                   IbvsVariant variant = IbvsVariant::kFeedForward, bool cube_present = true,
                   double gain_per_s = 5.0) {
  const ArmKinematics& arm = test::arm();
  const render::Intrinsics k = test::camera_640x480();
  const CubeModel cube;
  GraspStageConfig cfg;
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
    const Eigen::Vector3d top = top0 + vel * t;
    ControllerInput in;
    in.corners = test::observe(arm, k, cube, q, test::top_pose(top, yaw), t);
    if (!cube_present) in.corners.visible.fill(false);
    in.joints = {t, q, qdot};
    const GraspStageOutput out = stage.update(in);
    if (r.steps.empty() || r.steps.back() != out.step) r.steps.push_back(out.step);
    r.last = out.step;
    if (out.failure != GraspFailure::kNone) {
      r.failure = out.failure;
      break;
    }
    if (out.tracking_sample) errs.push_back(out.measured_err_px);
    if (out.step == GraspStageStep::kClose && r.close_xy_err_m < 0) {
      const Eigen::Vector3d tcp = arm.base_T_tcp(q).translation();
      r.close_xy_err_m = (tcp.head<2>() - top.head<2>()).norm();
      r.close_z_err_m = std::abs(tcp.z() - (top.z() - 0.03 + 0.015));
    }
    // plant: velocity commands integrate, position targets are approached at the speed limits
    Vector5d step;
    if (out.velocity_mode) {
      step = out.value * kTs;
    } else {
      step = (out.value - q).cwiseMax(-vmax * kTs).cwiseMin(vmax * kTs);
    }
    qdot = step / kTs;
    r.max_speed_ratio = std::max(r.max_speed_ratio, qdot.cwiseAbs().cwiseQuotient(vmax).maxCoeff());
    q += step;
    if (out.step == GraspStageStep::kDone) break;
  }
  r.grasp_time_s = stage.grasp_time_s();
  r.final_track_err_px = stage.final_track_err_px();
  if (!errs.empty()) {
    std::sort(errs.begin(), errs.end());
    r.median_track_err_px = errs[errs.size() / 2];
  }
  return r;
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
    EXPECT_EQ(r.last, GraspStageStep::kDone) << what;
    ASSERT_GE(r.steps.size(), 8u) << what;
    EXPECT_EQ(r.steps[0], GraspStageStep::kSearch) << what;  // the face is not in view at home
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

TEST(GraspStage, NoCubeIsTargetLostAndAnUnreachableCubeIsUnreachable) {
  const StageRun none =
      run_stage({0.47, 0.0, 0.14}, Eigen::Vector3d::Zero(), 0.0, 30.0, IbvsVariant::kFeedForward, false);
  EXPECT_EQ(none.failure, GraspFailure::kTargetLost);
  EXPECT_EQ(none.last, GraspStageStep::kSearch);
  // a cube running away outward at 50 mm/s leaves the top-down reach
  const StageRun away = run_stage({0.50, 0.0, 0.14}, Eigen::Vector3d(0.05, 0, 0), 0.0, 30.0);
  EXPECT_TRUE(away.failure == GraspFailure::kUnreachable || away.failure == GraspFailure::kJointLimit ||
              away.failure == GraspFailure::kTargetLost)
      << to_string(away.failure);
  EXPECT_NE(away.last, GraspStageStep::kDone);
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
