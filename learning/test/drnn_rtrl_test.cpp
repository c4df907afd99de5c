// RTRL sensitivities (eq. 12) against central finite differences of the outputs (eq. 7), σ = 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "learning/drnn.h"

namespace vsgrasp::learning {
namespace {

// Runs `steps` deterministic steps from the zero state; returns y(t) of every step (N × steps).
Eigen::MatrixXd run(const DrnnConfig& cfg, const Eigen::MatrixXd& w, const Eigen::MatrixXd& xs) {
  Drnn net(cfg);
  net.set_weights(w);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(cfg.n_units);
  Eigen::MatrixXd ys(cfg.n_units, xs.cols());
  for (Eigen::Index t = 0; t < xs.cols(); ++t) {
    net.step_with_noise(xs.col(t), zero);
    ys.col(t) = net.y();
  }
  return ys;
}

void check_against_finite_differences(const DrnnConfig& cfg, int steps, int max_weights_checked,
                                      unsigned seed) {
  std::mt19937_64 rng(seed);
  Drnn net(cfg);
  net.randomize_weights(rng, 0.4);
  const Eigen::MatrixXd w = net.weights();
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd xs(cfg.n_inputs, steps);
  for (Eigen::Index i = 0; i < xs.size(); ++i) xs.data()[i] = normal(rng);

  // RTRL: Z after every step
  std::vector<Eigen::MatrixXd> z_at(steps);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(cfg.n_units);
  for (int t = 0; t < steps; ++t) {
    net.step_with_noise(xs.col(t), zero);
    z_at[t] = net.sensitivities();
  }

  // which weights: all, or an evenly spread subset
  const int n_w = static_cast<int>(w.size());
  const int stride = std::max(1, n_w / max_weights_checked);
  const double eps = 1e-6;
  int checked = 0;
  double worst = 0.0;
  for (int flat = 0; flat < n_w; flat += stride, ++checked) {
    Eigen::MatrixXd wp = w, wm = w;
    wp.data()[flat] += eps;
    wm.data()[flat] -= eps;
    const Eigen::MatrixXd fd = (run(cfg, wp, xs) - run(cfg, wm, xs)) / (2 * eps);
    for (int t = 0; t < steps; ++t) {
      for (int k = 0; k < cfg.n_units; ++k) {
        const double z = z_at[t](k, flat), d = fd(k, t);
        const double rel = std::abs(z - d) / std::max(std::abs(d), 1e-4);
        worst = std::max(worst, rel);
        ASSERT_LE(rel, 1e-5) << "weight " << flat << " (p=" << flat % cfg.n_units
                             << ", q=" << flat / cfg.n_units << ") unit " << k << " step " << t << ": rtrl "
                             << z << " fd " << d;
      }
    }
  }
  EXPECT_GT(checked, 0);
  ::testing::Test::RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(DrnnRtrl, WeightedInputsMatchFiniteDifferencesAllWeights) {
  check_against_finite_differences({6, 3, 2, Activation::kTanh, InputCoupling::kWeighted}, 25, 1000, 1);
}

TEST(DrnnRtrl, DirectInputsMatchFiniteDifferences) {
  check_against_finite_differences({7, 3, 2, Activation::kTanh, InputCoupling::kDirect}, 25, 1000, 2);
}

TEST(DrnnRtrl, LogisticMatchesFiniteDifferences) {
  check_against_finite_differences({5, 2, 1, Activation::kLogistic, InputCoupling::kWeighted}, 25, 1000, 3);
}

TEST(DrnnRtrl, PaperSizeMatchesFiniteDifferencesOnSubset) {
  check_against_finite_differences({30, 8, 5, Activation::kTanh, InputCoupling::kWeighted}, 20, 60, 4);
}

TEST(Drnn, NoiseIsAddedAndSizesAreChecked) {
  Drnn net({4, 2, 2, Activation::kTanh, InputCoupling::kWeighted});
  std::mt19937_64 rng(5);
  net.randomize_weights(rng, 0.3);
  net.step(Eigen::Vector2d(0.1, -0.2), 0.5, rng, /*noise_on_outputs_only=*/true);
  EXPECT_NE(net.last_noise()(0), 0.0);
  EXPECT_EQ(net.last_noise()(2), 0.0);
  EXPECT_EQ(net.last_noise()(3), 0.0);
  EXPECT_TRUE((net.y() - net.mu() - net.last_noise()).isZero(1e-15));
  EXPECT_THROW(net.step(Eigen::Vector3d::Zero(), 0.1, rng), std::invalid_argument);
  EXPECT_THROW(net.step(Eigen::Vector2d::Zero(), -1.0, rng), std::invalid_argument);
  EXPECT_THROW(Drnn({3, 4, 1, Activation::kTanh, InputCoupling::kDirect}), std::invalid_argument);
  EXPECT_THROW(Drnn({3, 1, 4, Activation::kTanh, InputCoupling::kWeighted}), std::invalid_argument);
}

}  // namespace
}  // namespace vsgrasp::learning
