// The FIRL servo adapter: it sees only perception-derived figures (the input types are checked at compile
// time like ibvs's), its net input is in s*'s canonical corner order whatever order the detector uses,
// a large error hands back to the grasp stage, and a pause starts a new learning segment. The velocity
// inputs (a variant) follow the same order and reach the net only when asked for.
#include <gtest/gtest.h>

#include <random>
#include <type_traits>

#include "runs/controllers/firl_episode_controller.h"
#include "runs/controllers/firl_servo.h"

namespace vsgrasp::runs {
namespace {

// the FIRL controller's only per-frame entry point takes the controller input, exactly like ibvs's
static_assert(std::is_same_v<decltype(&FirlEpisodeController::update),
                             ControlCommand (FirlEpisodeController::*)(const control::ControllerInput&)>);
static_assert(std::is_same_v<decltype(&IbvsEpisodeController::update),
                             ControlCommand (IbvsEpisodeController::*)(const control::ControllerInput&)>);
// the servo law reads the servo's per-frame figures (computed from ControllerInput) and the time only
static_assert(std::is_same_v<decltype(&FirlServo::command),
                             control::ServoCommand (FirlServo::*)(const control::IbvsOutput&, double)>);

learning::FirlLearner make_learner(bool frozen, int n_inputs = 8) {
  learning::FirlConfig c;
  c.net = {12, n_inputs, 5, learning::Activation::kTanh, learning::InputCoupling::kWeighted};
  c.rule = learning::LearningRule::kSrv;
  c.sigma_from_eq8 = false;
  c.frozen = frozen;
  std::mt19937_64 rng(4);
  return learning::FirlLearner(
      c, learning::FuzzyCritic::from_file(std::string(VSGRASP_ASSETS_DIR) + "/critic/firl_critic.fll"), rng);
}

/// Corners s and s* of a square, listed in the detector order `perm` (perm[i] = s* corner of detector i).
control::IbvsOutput frame(const std::array<int, 4>& perm, double offset_px) {
  const std::array<Eigen::Vector2d, 4> ref = {Eigen::Vector2d(300, 200), Eigen::Vector2d(340, 200),
                                              Eigen::Vector2d(340, 240), Eigen::Vector2d(300, 240)};
  const std::array<Eigen::Vector2d, 4> err = {Eigen::Vector2d(1, 2), Eigen::Vector2d(-3, 0.5),
                                              Eigen::Vector2d(2, -1), Eigen::Vector2d(0.5, 4)};
  control::IbvsOutput o;
  o.status = control::ControlStatus::kOk;
  o.order_valid = true;
  double sum = 0;
  for (int i = 0; i < 4; ++i) {
    const int k = perm[i];
    o.reference_px[i] = ref[k];
    o.features_px[i] = ref[k] + offset_px * err[k];
    o.used[i] = true;
    o.reference_order[k] = i;
    o.feature_velocity_pxps[i] = Eigen::Vector2d(10.0 * k, -5.0);  // the cube's image motion, per s* corner
    o.reference_velocity_pxps[i] = Eigen::Vector2d(2.0, 1.0 * k);
    sum += (offset_px * err[k]).norm();
  }
  o.err_px = sum / 4;
  return o;
}

TEST(FirlServo, NetInputFollowsTheReferenceOrderNotTheDetectorOrder) {
  learning::FirlLearner a = make_learner(true), b = make_learner(true);
  FirlServoSettings s;
  FirlServo sa(a, s, 1), sb(b, s, 1);
  for (int t = 0; t < 5; ++t) {
    const auto ca = sa.command(frame({0, 1, 2, 3}, 1.0 + t), 0.02 * t);
    const auto cb = sb.command(frame({2, 3, 0, 1}, 1.0 + t), 0.02 * t);
    ASSERT_EQ(ca.kind, control::ServoCommand::Kind::kCommand);
    EXPECT_EQ(ca.qdot_radps, cb.qdot_radps) << "frame " << t;
  }
  EXPECT_EQ(sa.segments(), 1);
}

TEST(FirlServo, VelocityInputsFollowTheReferenceOrderAndReachTheNetOnlyWhenAskedFor) {
  FirlServoSettings with_velocity;
  with_velocity.velocity_inputs = true;
  const auto faster = [](control::IbvsOutput o) {
    for (auto& v : o.feature_velocity_pxps) v *= 3.0;
    return o;
  };
  {  // 16 inputs: the detector order does not matter, the velocities do
    learning::FirlLearner a = make_learner(true, 16), b = make_learner(true, 16), c = make_learner(true, 16);
    FirlServo sa(a, with_velocity, 1), sb(b, with_velocity, 1), sc(c, with_velocity, 1);
    const auto ca = sa.command(frame({0, 1, 2, 3}, 1.0), 0.0);
    const auto cb = sb.command(frame({3, 0, 1, 2}, 1.0), 0.0);
    const auto cc = sc.command(faster(frame({0, 1, 2, 3}, 1.0)), 0.0);
    ASSERT_EQ(ca.kind, control::ServoCommand::Kind::kCommand);
    EXPECT_EQ(ca.qdot_radps, cb.qdot_radps);
    EXPECT_GT((ca.qdot_radps - cc.qdot_radps).norm(), 1e-6) << "the velocity inputs did not reach the net";
  }
  {  // the paper's 8 inputs: velocities are not seen
    learning::FirlLearner a = make_learner(true), b = make_learner(true);
    FirlServo sa(a, FirlServoSettings{}, 1), sb(b, FirlServoSettings{}, 1);
    EXPECT_EQ(sa.command(frame({0, 1, 2, 3}, 1.0), 0.0).qdot_radps,
              sb.command(faster(frame({0, 1, 2, 3}, 1.0)), 0.0).qdot_radps);
  }
}

TEST(FirlServo, LargeErrorFallsBackAndPauseStartsANewSegment) {
  learning::FirlLearner l = make_learner(false);
  FirlServoSettings s;
  s.fallback_err_px = 10.0;
  FirlServo servo(l, s, 2);
  EXPECT_EQ(servo.command(frame({0, 1, 2, 3}, 1.0), 0.0).kind, control::ServoCommand::Kind::kCommand);
  EXPECT_EQ(servo.command(frame({0, 1, 2, 3}, 10.0), 0.02).kind, control::ServoCommand::Kind::kFallback);
  EXPECT_EQ(servo.samples().back().reinforcement, -1.0);  // the action that led there is punished
  EXPECT_EQ(servo.fallbacks(), 1);
  EXPECT_EQ(servo.command(frame({0, 1, 2, 3}, 1.0), 0.04).kind, control::ServoCommand::Kind::kCommand);
  servo.pause(0.06);
  servo.command(frame({0, 1, 2, 3}, 1.0), 0.08);
  EXPECT_EQ(servo.segments(), 3);
  EXPECT_EQ(servo.samples().back().derr_px, 0.0);  // Δe = 0 on a segment's first step
}

TEST(FirlServo, OutputsStayWithinTheConfiguredJointSpeeds) {
  learning::FirlLearner l = make_learner(false);
  FirlServoSettings s;
  s.output_speed_radps << 0.1, 0.2, 0.3, 0.4, 0.5;
  FirlServo servo(l, s, 3);
  for (int t = 0; t < 50; ++t) {
    const auto c = servo.command(frame({1, 2, 3, 0}, 5.0), 0.02 * t);
    for (int j = 0; j < 5; ++j) EXPECT_LE(std::abs(c.qdot_radps(j)), s.output_speed_radps(j) + 1e-15);
  }
}

TEST(FirlServo, MissingCornerHandsBackToTheStage) {
  learning::FirlLearner l = make_learner(true);
  FirlServo servo(l, FirlServoSettings{}, 1);
  control::IbvsOutput o = frame({0, 1, 2, 3}, 1.0);
  o.used[2] = false;
  EXPECT_EQ(servo.command(o, 0.0).kind, control::ServoCommand::Kind::kFallback);
}

}  // namespace
}  // namespace vsgrasp::runs
