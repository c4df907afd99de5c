// The classical servo in a kinematic loop (no physics): features from the arm's FK and the projection of the
// cube, q += qdot Ts. Static target: converges to s* (and so to the pre-grasp pose). Moving target
// (10 mm/s): the proportional law lags by ~v/lambda; the Kalman one-step prediction reduces the lag
// slightly, the feed-forward variant removes it. Speed saturation is respected throughout.
#include <gtest/gtest.h>

#include <random>

#include "control/ibvs_controller.h"
#include "test_scene.h"

namespace vsgrasp::control {
namespace {

constexpr double kTs = 0.02;

struct LoopResult {
  double final_err_px = 0;
  double mean_err_late_px = 0;  // mean eq. (14) (measured corners vs s*) over the second half
  double max_speed_ratio = 0;   // max_i |qdot_i| / limit_i over the run
  int steps_to_1px = -1;
  int saturated_steps = 0;
  int lost_steps = 0;
  Vector5d q_final;
};

struct Loop {
  const ArmKinematics& arm = test::arm();
  render::Intrinsics k = test::camera_640x480();
  CubeModel cube;
  double height = 0.10;
  ReferenceFeatures ref = reference_features(arm, k, cube, height);

  // cube top starts at top0, moves with velocity vel (m/s), yaw fixed; noise on the corners (px)
  LoopResult run(const IbvsConfig& cfg, const Vector5d& q0, const Eigen::Vector3d& top0, double yaw,
                 const Eigen::Vector3d& vel, int steps, double noise_px = 0.0, std::uint64_t seed = 1,
                 int hidden_corner = -1, int hidden_from = 0, int hidden_to = 0) const {
    IbvsController ctl(arm, k, cube, ref, cfg);
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, noise_px > 0 ? noise_px : 1.0);
    LoopResult r;
    Vector5d q = q0, qdot = Vector5d::Zero();
    double sum = 0;
    int n = 0;
    const Vector5d max = arm.max_speed_radps();
    for (int step = 0; step < steps; ++step) {
      const double t = step * kTs;
      ControllerInput in;
      in.corners = test::observe(arm, k, cube, q, test::top_pose(top0 + vel * t, yaw), t);
      const perception::CornerMeasurement clean = in.corners;
      if (noise_px > 0)
        for (auto& p : in.corners.px) p += Eigen::Vector2d(noise(rng), noise(rng));
      if (hidden_corner >= 0 && step >= hidden_from && step < hidden_to)
        in.corners.visible[hidden_corner] = false;
      in.joints = {t, q, qdot};
      const IbvsOutput out = ctl.update(in);
      if (out.status != ControlStatus::kOk) ++r.lost_steps;
      if (out.saturation_scale < 1.0) ++r.saturated_steps;
      qdot = out.qdot_radps;
      r.max_speed_ratio = std::max(r.max_speed_ratio, qdot.cwiseAbs().cwiseQuotient(max).maxCoeff());
      // true error of the (noise-free) corners against s*, matched by image position
      Corners2d seen;
      for (int i = 0; i < kNumCorners; ++i) seen[i] = clean.px[i];
      const auto order = clockwise_order(seen);
      Corners2d matched;
      for (int i = 0; i < kNumCorners; ++i) matched[i] = seen[order[i]];
      const double e = mean_corner_error_px(matched, ref.px);
      if (r.steps_to_1px < 0 && e < 1.0) r.steps_to_1px = step;
      if (step >= steps / 2) {
        sum += e;
        ++n;
      }
      r.final_err_px = e;
      q += qdot * kTs;
    }
    r.mean_err_late_px = sum / n;
    r.q_final = q;
    return r;
  }
};

TEST(Ibvs, StaticTargetConvergesToTheReferenceAndThePreGraspPose) {
  const Loop loop;
  const TopDownIk ik(loop.arm);
  const Eigen::Vector3d top(0.47, 0.04, 0.03);
  const double yaw = 0.25;
  // start 3 cm off, 4 cm higher and 20 deg turned from the pre-grasp, hand vertical
  const IkResult start = ik.solve(top + Eigen::Vector3d(0.03, -0.02, loop.height + 0.04), yaw + 0.35, 0.0);
  ASSERT_TRUE(start.ok());
  const IkResult goal = pregrasp_ik(ik, loop.cube, top, yaw, loop.height, start.q_rad(4));
  ASSERT_TRUE(goal.ok());
  // (kApparentSize is left out: its single depth is biased for the 35 deg tilted camera of assets/rvm2 and
  // the law then settles ~5-8 px off s*, 3-5 cm from the pre-grasp - measured, docs/closed_loop.md)
  for (const auto depth : {DepthMode::kHorizontalPlane, DepthMode::kReference}) {
    for (const auto variant :
         {IbvsVariant::kPlain, IbvsVariant::kKalmanPrediction, IbvsVariant::kFeedForward}) {
      IbvsConfig cfg;
      cfg.variant = variant;
      cfg.depth_mode = depth;
      cfg.gain_per_s = 5.0;
      const LoopResult r = loop.run(cfg, start.q_rad, top, yaw, Eigen::Vector3d::Zero(), 250);
      const std::string what = to_string(variant) + (depth == DepthMode::kReference ? " Z*" : " Z(plane)");
      // stated: below 0.05 px after 250 steps (5 s) at lambda = 5/s, under 1 px within 150 steps (3 s)
      EXPECT_LT(r.final_err_px, 0.05) << what;
      EXPECT_GE(r.steps_to_1px, 0) << what;
      EXPECT_LT(r.steps_to_1px, 150) << what;
      EXPECT_EQ(r.lost_steps, 0) << what;
      EXPECT_LE(r.max_speed_ratio, 1.0 + 1e-12) << what;
      // s* is reachable only at the pre-grasp: the TCP ends there
      EXPECT_LT((loop.arm.base_T_tcp(r.q_final).translation() - loop.arm.base_T_tcp(goal.q_rad).translation())
                    .norm(),
                1e-3)
          << what;
    }
  }
}

TEST(Ibvs, SpeedSaturationHoldsWithAHighGainAndALargeError) {
  const Loop loop;
  const TopDownIk ik(loop.arm);
  const Eigen::Vector3d top(0.47, 0.0, 0.03);
  const IkResult start = ik.solve(top + Eigen::Vector3d(-0.03, 0.03, loop.height + 0.05), 0.5, 0.0);
  ASSERT_TRUE(start.ok());
  IbvsConfig cfg;
  cfg.gain_per_s = 40.0;
  cfg.speed_fraction = 0.25;
  const LoopResult r = loop.run(cfg, start.q_rad, top, 0.0, Eigen::Vector3d::Zero(), 300);
  EXPECT_EQ(r.lost_steps, 0);
  EXPECT_GT(r.saturated_steps, 0);
  EXPECT_LE(r.max_speed_ratio, 0.25 * (1.0 + 1e-12));
  EXPECT_LT(r.final_err_px, 0.5);
}

// Tracking a cube moving at 10 mm/s (the paper's speed) from the pre-grasp. Measured lag: mean eq. (14)
// error over the last 5 s of 10 s.
TEST(Ibvs, FeedForwardAndKalmanVariantsLagLessThanThePlainLaw) {
  const Loop loop;
  const TopDownIk ik(loop.arm);
  const Eigen::Vector3d top(0.45, -0.03, 0.03),
      vel = 0.010 * Eigen::Vector3d(std::cos(0.6), std::sin(0.6), 0);
  const double yaw = -0.2;
  const IkResult start = pregrasp_ik(ik, loop.cube, top, yaw, loop.height);
  ASSERT_TRUE(start.ok());
  for (const double noise : {0.0, 0.5}) {
    double lag[3];
    for (const auto variant :
         {IbvsVariant::kPlain, IbvsVariant::kKalmanPrediction, IbvsVariant::kFeedForward}) {
      IbvsConfig cfg;
      cfg.variant = variant;
      cfg.gain_per_s = 5.0;
      const LoopResult r = loop.run(cfg, start.q_rad, top, yaw, vel, 500, noise, 99);
      EXPECT_EQ(r.lost_steps, 0);
      EXPECT_LE(r.max_speed_ratio, 1.0 + 1e-12);
      lag[static_cast<int>(variant)] = r.mean_err_late_px;
      RecordProperty(to_string(variant) + (noise > 0 ? "_noisy" : "") + "_lag_px",
                     std::to_string(r.mean_err_late_px));
    }
    const double plain = lag[0], kalman = lag[1], ff = lag[2];
    // plain ~ |s_dot| / lambda: 10 mm/s at 0.24 m ~ 17 px/s -> ~3.5 px at lambda = 5/s
    EXPECT_GT(plain, 2.0) << noise;
    EXPECT_LT(kalman, plain) << noise;     // eq. (6) looks one frame ahead: lag (1/lambda - Ts) |s_dot|
    EXPECT_LT(ff, 0.25 * plain) << noise;  // feed-forward removes the lag
    // the paper-literal filter on raw image coordinates: at steady state the image is still, so eq. (6)
    // predicts no motion and the lag stays that of the plain law
    IbvsConfig cfg;
    cfg.variant = IbvsVariant::kKalmanPrediction;
    cfg.gain_per_s = 5.0;
    cfg.kalman_ego_compensation = false;
    const LoopResult raw = loop.run(cfg, start.q_rad, top, yaw, vel, 500, noise, 99);
    EXPECT_EQ(raw.lost_steps, 0);
    EXPECT_NEAR(raw.mean_err_late_px, plain, 0.1 * plain) << noise;
    std::printf(
        "noise %.1f px: lag plain %.3f px, kalman %.3f px, feedforward %.3f px; kalman on raw coordinates "
        "%.3f px\n",
        noise, plain, kalman, ff, raw.mean_err_late_px);
  }
}

// A corner hidden for 8 frames while tracking: plain servoes on the other three, the Kalman variants on the
// prediction of the hidden one; nothing is lost and the lag stays as without the occlusion.
TEST(Ibvs, HiddenCornerIsBridged) {
  const Loop loop;
  const TopDownIk ik(loop.arm);
  const Eigen::Vector3d top(0.45, -0.03, 0.03), vel(0.010, 0.0, 0.0);
  const IkResult start = pregrasp_ik(ik, loop.cube, top, 0.0, loop.height);
  ASSERT_TRUE(start.ok());
  for (const auto variant :
       {IbvsVariant::kPlain, IbvsVariant::kKalmanPrediction, IbvsVariant::kFeedForward}) {
    IbvsConfig cfg;
    cfg.variant = variant;
    const LoopResult clear = loop.run(cfg, start.q_rad, top, 0.0, vel, 400);
    const LoopResult hidden = loop.run(cfg, start.q_rad, top, 0.0, vel, 400, 0.0, 1, 2, 300, 308);
    EXPECT_EQ(hidden.lost_steps, 0) << to_string(variant);
    EXPECT_NEAR(hidden.mean_err_late_px, clear.mean_err_late_px, 0.05 + 0.05 * clear.mean_err_late_px)
        << to_string(variant);
  }
}

TEST(Ibvs, NoCornersMeansTargetLostAndZeroCommand) {
  const Loop loop;
  IbvsController ctl(loop.arm, loop.k, loop.cube, loop.ref, IbvsConfig{});
  ControllerInput in;  // nothing visible
  const IbvsOutput out = ctl.update(in);
  EXPECT_EQ(out.status, ControlStatus::kTargetLost);
  EXPECT_EQ(out.qdot_radps, Vector5d::Zero());
  in.joints.q_rad(0) = std::nan("");
  EXPECT_THROW(ctl.update(in), std::invalid_argument);
  IbvsConfig bad;
  bad.gain_per_s = 0.0;
  EXPECT_THROW(IbvsController(loop.arm, loop.k, loop.cube, loop.ref, bad), std::invalid_argument);
  IbvsConfig raw_ff;
  raw_ff.variant = IbvsVariant::kFeedForward;
  raw_ff.kalman_ego_compensation = false;
  EXPECT_THROW(IbvsController(loop.arm, loop.k, loop.cube, loop.ref, raw_ff), std::invalid_argument);
}

}  // namespace
}  // namespace vsgrasp::control
