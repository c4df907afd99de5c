// Toy learning task: 1-D tracking of a drifting target through the real FIRL critic.
//
// Plant (per camera frame, Ts = 0.02 s): position p [px]; the network's output a = y_0 commands the speed
// v = v_max · clamp(a, −1, 1) (v_max = 100 px/s, 2 px per frame); the target g drifts at 20 px/s and turns
// around every 3 s. The network sees x = (g − p)/20 px (the error itself, scaled, docs/design.md §8), the
// critic sees e = |g − p| and Δe = e(t) − e(t−1). Episodes of 10 s start 40 px away; weights are kept across
// episodes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "learning/firl_learner.h"

namespace vsgrasp::learning {
namespace {

const std::string kAsset = std::string(VSGRASP_ASSETS_DIR) + "/critic/firl_critic.fll";

struct ToyResult {
  std::vector<double> episode_mean_err_px;
  LearnerStatus status = LearnerStatus::kOk;
};

ToyResult run_toy(const FirlConfig& config, int episodes, unsigned seed) {
  std::mt19937_64 rng(seed);
  FirlLearner learner(config, FuzzyCritic::from_file(kAsset), rng);
  constexpr double kTs = 0.02, kVmax = 100.0, kDrift = 20.0;
  constexpr int kSteps = 500;
  ToyResult out;
  std::uniform_real_distribution<double> side(0.0, 1.0);
  for (int ep = 0; ep < episodes; ++ep) {
    learner.begin_episode();
    const double sign = side(rng) < 0.5 ? -1.0 : 1.0;
    double g = 0.0, p = g - sign * 40.0, prev_e = std::abs(g - p), sum = 0.0;
    double a = 0.0;
    for (int t = 0; t < kSteps; ++t) {
      // plant responds to the last action
      p += kVmax * std::clamp(a, -1.0, 1.0) * kTs;
      g += kDrift * kTs * ((t / 150) % 2 == 0 ? 1.0 : -1.0);
      const double e = std::abs(g - p);
      const double de = t == 0 ? 0.0 : e - prev_e;
      prev_e = e;
      sum += e;
      Eigen::VectorXd x(1);
      x << (g - p) / 20.0;
      const FirlStepResult r = learner.step(x, e, de, rng);
      if (r.status != LearnerStatus::kOk) {
        out.status = r.status;
        return out;
      }
      a = learner.outputs()(0);
    }
    out.episode_mean_err_px.push_back(sum / kSteps);
  }
  return out;
}

double mean(const std::vector<double>& v, std::size_t from, std::size_t to) {
  double s = 0;
  for (std::size_t i = from; i < to; ++i) s += v[i];
  return s / static_cast<double>(to - from);
}

FirlConfig paper_config() {
  FirlConfig c;
  c.net = {10, 1, 1, Activation::kTanh, InputCoupling::kWeighted};
  c.rule = LearningRule::kPaper;
  c.learning_rate = 1e-3;
  c.sigma_schedule = {1.0, 0.01, 1.0};
  c.initial_weight_stddev = 0.1;
  return c;
}

FirlConfig srv_config() {
  FirlConfig c = paper_config();
  c.rule = LearningRule::kSrv;  // docs/design.md §8 recipe
  c.sigma_from_eq8 = false;
  c.constant_sigma = 0.15;
  c.noise_on_outputs_only = true;
  c.baseline_rate = 0.05;
  c.max_update_norm = 0.05;
  c.zero_output_rows = true;
  c.learning_rate = 3e-3;
  return c;
}

void print(const char* name, unsigned seed, const ToyResult& r) {
  std::printf("%-7s seed %u, mean |e| px per episode:", name, seed);
  for (double v : r.episode_mean_err_px) std::printf(" %.1f", v);
  std::printf("\n");
}

constexpr int kEpisodes = 30;

// The paper rule (eq. 8-13 verbatim, σ clipped to [0.01, 1]) does learn here: the error falls, and stays
// well below that of the same network with learning switched off (η = 1e-12).
TEST(ToyLearning, PaperRuleErrorFalls) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const ToyResult learned = run_toy(paper_config(), kEpisodes, seed);
    FirlConfig frozen_config = paper_config();
    frozen_config.learning_rate = 1e-12;
    const ToyResult frozen = run_toy(frozen_config, kEpisodes, seed);
    ASSERT_EQ(learned.status, LearnerStatus::kOk);
    ASSERT_EQ(learned.episode_mean_err_px.size(), static_cast<std::size_t>(kEpisodes));
    print("paper", seed, learned);
    print("frozen", seed, frozen);
    const auto& e = learned.episode_mean_err_px;
    const double first = mean(e, 0, 2), last = mean(e, kEpisodes - 5, kEpisodes);
    EXPECT_LT(last, 0.5 * first) << "seed " << seed;
    EXPECT_LT(last, 10.0) << "seed " << seed;
    EXPECT_LT(last, 0.6 * mean(frozen.episode_mean_err_px, kEpisodes - 5, kEpisodes)) << "seed " << seed;
  }
}

// The principled SRV/REINFORCE variant learns faster and further.
TEST(ToyLearning, SrvRuleErrorFalls) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const ToyResult learned = run_toy(srv_config(), kEpisodes, seed);
    ASSERT_EQ(learned.status, LearnerStatus::kOk);
    print("srv", seed, learned);
    const auto& e = learned.episode_mean_err_px;
    const double first = mean(e, 0, 2), last = mean(e, kEpisodes - 5, kEpisodes);
    EXPECT_LT(last, 0.3 * first) << "seed " << seed;
    EXPECT_LT(last, 5.0) << "seed " << seed;
  }
}

}  // namespace
}  // namespace vsgrasp::learning
