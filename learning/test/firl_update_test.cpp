// Eq. (12) and (13) on a 3-unit net computed by hand / explicit scalar loops; the FIRL step order
// (credit of the previous action, eq. 8, divergence reporting).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "learning/firl_learner.h"

namespace vsgrasp::learning {
namespace {

const std::string kAsset = std::string(VSGRASP_ASSETS_DIR) + "/critic/firl_critic.fll";

// N = 3 units, M = 1 input, K = 2 outputs, weighted: W is 3×4, column 3 = input weights.
DrnnConfig three_unit() { return {3, 1, 2, Activation::kTanh, InputCoupling::kWeighted}; }

Eigen::MatrixXd three_unit_weights() {
  Eigen::MatrixXd w(3, 4);
  w << 0.2, -0.4, 0.1, 0.5,  //
      0.3, 0.1, -0.2, -0.7,  //
      -0.5, 0.6, 0.25, 0.9;
  return w;
}

TEST(PaperUpdate, FirstStepByHand) {
  Drnn net(three_unit());
  net.set_weights(three_unit_weights());
  // From the zero state with x = 1 and noise (0.1, -0.05, 0): h_i = w_i3, y_i = tanh(w_i3) + n_i,
  // z^i_pq = f'(h_i) δ_ip v_q with v = (0, 0, 0, 1): only z^i_{i,3} = 1 − tanh²(w_i3) is non-zero.
  net.step_with_noise(Eigen::VectorXd::Constant(1, 1.0), Eigen::Vector3d(0.1, -0.05, 0.0));
  const double y0 = std::tanh(0.5) + 0.1;    // 0.5621171572600097
  const double y1 = std::tanh(-0.7) - 0.05;  // -0.6543677771171636
  EXPECT_NEAR(net.y()(0), 0.5621171572600097, 1e-15);
  EXPECT_NEAR(net.y()(1), -0.6543677771171636, 1e-15);
  const double f0 = 1 - std::pow(std::tanh(0.5), 2), f1 = 1 - std::pow(std::tanh(-0.7), 2);
  // eq. (13) with η = 0.1, r = 0.5: Δw_pq = η r Σ_k |1 − r| y_k z^k_pq → only Δw_03 and Δw_13.
  Eigen::MatrixXd dw;
  paper_weight_change(net, 0.5, 0.1, dw);
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(3, 4);
  expected(0, 3) = 0.1 * 0.5 * 0.5 * y0 * f0;  // = 0.025 · 0.56212 · 0.78645 = 0.011052
  expected(1, 3) = 0.1 * 0.5 * 0.5 * y1 * f1;
  EXPECT_NEAR(expected(0, 3), 0.0110518, 1e-6);
  EXPECT_LT((dw - expected).cwiseAbs().maxCoeff(), 1e-15) << dw;
}

TEST(PaperUpdate, SecondStepMatchesExplicitLoopsOfEq12And13) {
  const Eigen::MatrixXd w = three_unit_weights();
  Drnn net(three_unit());
  net.set_weights(w);
  const double x1 = 0.8, x2 = -0.6;
  const Eigen::Vector3d n1(0.05, -0.1, 0.2), n2(-0.02, 0.07, 0.0);
  net.step_with_noise(Eigen::VectorXd::Constant(1, x1), n1);
  net.step_with_noise(Eigen::VectorXd::Constant(1, x2), n2);

  // explicit scalar version of eq. (7) and (12), z[i][p][q]
  double y[3] = {0, 0, 0}, z[3][3][4] = {};
  const double xs[2] = {x1, x2};
  const Eigen::Vector3d ns[2] = {n1, n2};
  for (int t = 0; t < 2; ++t) {
    const double v[4] = {y[0], y[1], y[2], xs[t]};
    double h[3], ynew[3], znew[3][3][4];
    for (int i = 0; i < 3; ++i) {
      h[i] = 0;
      for (int j = 0; j < 4; ++j) h[i] += w(i, j) * v[j];
      ynew[i] = std::tanh(h[i]) + ns[t](i);
      const double fp = 1 - std::tanh(h[i]) * std::tanh(h[i]);
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 4; ++q) {
          double s = (i == p ? v[q] : 0.0);
          for (int j = 0; j < 3; ++j) s += w(i, j) * z[j][p][q];
          znew[i][p][q] = fp * s;
        }
    }
    std::copy(ynew, ynew + 3, y);
    std::copy(&znew[0][0][0], &znew[0][0][0] + 36, &z[0][0][0]);
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(net.y()(i), y[i], 1e-14);
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 4; ++q) EXPECT_NEAR(net.sensitivities()(i, p + 3 * q), z[i][p][q], 1e-14);
  }
  // eq. (13) with r = -0.6, η = 0.05: E_k = |1 − r| y_k, k ∈ {0, 1}
  const double r = -0.6, eta = 0.05;
  Eigen::MatrixXd dw;
  paper_weight_change(net, r, eta, dw);
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 4; ++q) {
      double s = 0;
      for (int k = 0; k < 2; ++k) s += std::abs(1 - r) * y[k] * z[k][p][q];
      EXPECT_NEAR(dw(p, q), eta * r * s, 1e-15) << p << "," << q;
    }
}

FirlConfig small_paper_config() {
  FirlConfig c;
  c.net = three_unit();
  c.rule = LearningRule::kPaper;
  c.learning_rate = 0.05;
  return c;
}

TEST(FirlLearner, PaperStepAppliesEq13ToThePreviousAction) {
  std::mt19937_64 rng(11);
  FirlLearner learner(small_paper_config(), FuzzyCritic::from_file(kAsset), rng);
  Eigen::VectorXd x(1);
  x << 0.4;
  // step 1: no previous action → no update; σ from eq. (8) with the critic's r
  const Eigen::MatrixXd w0 = learner.drnn().weights();
  FirlStepResult s1 = learner.step(x, 10.0, 0.0, rng);
  EXPECT_FALSE(s1.updated);
  EXPECT_EQ(learner.drnn().weights(), w0);
  FuzzyCritic critic = FuzzyCritic::from_file(kAsset);
  const double r1 = critic.evaluate(10.0, 0.0);
  EXPECT_DOUBLE_EQ(s1.reinforcement, r1);
  ASSERT_LT(r1, 0.0);                        // e = 10 px steady is bad (MM·ZE → BD) in our table
  EXPECT_DOUBLE_EQ(s1.sigma, std::abs(r1));  // eq. (8), r < 0, first term of the sum

  // step 2: the update credits action 1 (y and z of step 1), using r of the new observation
  const Eigen::VectorXd y1 = learner.drnn().y();
  const Eigen::MatrixXd z1 = learner.drnn().sensitivities();
  const Eigen::MatrixXd w1 = learner.drnn().weights();
  x << -0.2;
  FirlStepResult s2 = learner.step(x, 9.0, -1.0, rng);
  ASSERT_TRUE(s2.updated);
  const double r2 = critic.evaluate(9.0, -1.0);
  EXPECT_DOUBLE_EQ(s2.reinforcement, r2);
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 4; ++q) {
      double s = 0;
      for (int k = 0; k < 2; ++k) s += std::abs(1 - r2) * y1(k) * z1(k, p + 3 * q);  // eq. (10), (13)
      EXPECT_NEAR(learner.drnn().weights()(p, q) - w1(p, q), 0.05 * r2 * s, 1e-15);
    }
  // σ(2): r2 > 0 → 1/S⁺ with S⁺ = r2 (r1 < 0 is in S⁻)
  ASSERT_GT(r2, 0.0);
  EXPECT_DOUBLE_EQ(s2.sigma, 1.0 / r2);

  // external reinforcement replaces the critic's value
  FirlStepResult s3 = learner.step(x, 9.0, -1.0, rng, -1.0);
  EXPECT_DOUBLE_EQ(s3.reinforcement, -1.0);
}

// A small paper-rule learner of `config`, its critic, noise stream and first input.
struct SmallLearner {
  explicit SmallLearner(const FirlConfig& config) : learner(config, FuzzyCritic::from_file(kAsset), rng) {}
  std::mt19937_64 rng{11};
  FirlLearner learner;
  FuzzyCritic critic = FuzzyCritic::from_file(kAsset);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 0.4);
};

FirlConfig small_paper_config_with(int credit_delay_steps, double reinforcement_scale) {
  FirlConfig c = small_paper_config();
  c.credit_delay_steps = credit_delay_steps;
  c.reinforcement_scale = reinforcement_scale;
  return c;
}

// credit_delay_steps 2: the r of step 3 credits the action of step 1 (its y and z), step 2 updates nothing,
// and a new episode waits two steps again.
TEST(FirlLearner, CreditDelayCreditsTheActionThatManyStepsBack) {
  SmallLearner s(small_paper_config_with(2, 1.0));
  auto& [rng, learner, critic, x] = s;
  EXPECT_FALSE(learner.step(x, 10.0, 0.0, rng).updated);
  const Eigen::VectorXd y1 = learner.drnn().y();
  const Eigen::MatrixXd z1 = learner.drnn().sensitivities();
  x << -0.2;
  const Eigen::MatrixXd w1 = learner.drnn().weights();
  EXPECT_FALSE(learner.step(x, 9.0, -1.0, rng).updated);
  EXPECT_EQ(learner.drnn().weights(), w1);
  x << 0.1;
  const FirlStepResult s3 = learner.step(x, 7.0, -2.0, rng);
  ASSERT_TRUE(s3.updated);
  const double r3 = critic.evaluate(7.0, -2.0);
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 4; ++q) {
      double s = 0;
      for (int k = 0; k < 2; ++k) s += std::abs(1 - r3) * y1(k) * z1(k, p + 3 * q);
      EXPECT_NEAR(learner.drnn().weights()(p, q) - w1(p, q), 0.05 * r3 * s, 1e-15);
    }
  learner.begin_episode();
  EXPECT_FALSE(learner.step(x, 7.0, 0.0, rng).updated);
  EXPECT_FALSE(learner.step(x, 7.0, 0.0, rng).updated);
  EXPECT_TRUE(learner.step(x, 7.0, 0.0, rng).updated);
}

// reinforcement_scale multiplies the critic's r and clips it to [-1, 1]; an external one is used as given.
TEST(FirlLearner, ReinforcementScaleMultipliesAndClipsTheCriticsValue) {
  SmallLearner s(small_paper_config_with(1, 0.3));
  EXPECT_DOUBLE_EQ(s.learner.step(s.x, 10.0, 0.0, s.rng).reinforcement, 0.3 * s.critic.evaluate(10.0, 0.0));
  EXPECT_DOUBLE_EQ(s.learner.step(s.x, 9.0, -1.0, s.rng, -1.0).reinforcement, -1.0);
  SmallLearner loud(small_paper_config_with(1, 100.0));
  const double r = loud.learner.step(loud.x, 10.0, 0.0, loud.rng).reinforcement;
  EXPECT_EQ(std::abs(r), 1.0) << r;
}

TEST(FirlLearner, DivergenceIsReportedNotContinued) {
  std::mt19937_64 rng(3);
  FirlConfig c = small_paper_config();
  c.learning_rate = 1e6;
  c.max_abs_weight = 50;
  FirlLearner learner(c, FuzzyCritic::from_file(kAsset), rng);
  Eigen::VectorXd x(1);
  x << 1.0;
  LearnerStatus status = LearnerStatus::kOk;
  for (int t = 0; t < 100 && status == LearnerStatus::kOk; ++t)
    status = learner.step(x, 30.0, 2.0, rng, -0.5).status;
  ASSERT_EQ(status, LearnerStatus::kDiverged);
  EXPECT_NE(learner.divergence_reason().find("max_abs_weight"), std::string::npos)
      << learner.divergence_reason();
  EXPECT_LE(learner.drnn().weights().cwiseAbs().maxCoeff(), 50.0);  // the offending update was undone
  EXPECT_THROW(learner.step(x, 30.0, 2.0, rng), LearnerDivergedError);

  FirlLearner nan_learner(small_paper_config(), FuzzyCritic::from_file(kAsset), rng);
  x << std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(nan_learner.step(x, 1.0, 0.0, rng).status, LearnerStatus::kDiverged);
  EXPECT_NE(nan_learner.divergence_reason().find("non-finite"), std::string::npos);
}

TEST(FirlLearner, SrvUpdateCorrelatesReinforcementWithNoise) {
  std::mt19937_64 rng(5);
  FirlConfig c = small_paper_config();
  c.rule = LearningRule::kSrv;
  c.sigma_from_eq8 = false;
  c.constant_sigma = 0.2;
  c.noise_on_outputs_only = true;
  c.baseline_rate = 0.5;
  c.learning_rate = 0.01;
  FirlLearner learner(c, FuzzyCritic::from_file(kAsset), rng);
  Eigen::VectorXd x(1);
  x << 0.3;
  learner.step(x, 5.0, 0.0, rng, 0.0);
  const Eigen::VectorXd noise = learner.drnn().y() - learner.drnn().mu();
  const Eigen::MatrixXd z = learner.drnn().sensitivities();
  const Eigen::MatrixXd w = learner.drnn().weights();
  EXPECT_EQ(noise(2), 0.0);             // hidden unit noise-free
  learner.step(x, 5.0, 0.0, rng, 0.8);  // baseline was 0 → advantage 0.8
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 4; ++q) {
      const double expect =
          0.01 * 0.8 * (noise(0) / 0.2 * z(0, p + 3 * q) + noise(1) / 0.2 * z(1, p + 3 * q));
      EXPECT_NEAR(learner.drnn().weights()(p, q) - w(p, q), expect, 1e-15);
    }
}

}  // namespace
}  // namespace vsgrasp::learning
