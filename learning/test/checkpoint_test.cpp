// Checkpoint save → load is bit-exact and continues identically; bad files give path:line: reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "learning/checkpoint.h"

namespace vsgrasp::learning {
namespace {

const std::string kAsset = std::string(VSGRASP_ASSETS_DIR) + "/critic/firl_critic.fll";

FirlConfig config() {
  FirlConfig c;
  c.net = {7, 3, 2, Activation::kTanh, InputCoupling::kWeighted};
  c.rule = LearningRule::kSrv;
  c.sigma_from_eq8 = false;
  return c;
}

std::string temp(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }

TEST(Checkpoint, RoundTripIsBitExactAndContinuesIdentically) {
  std::mt19937_64 rng(1);
  FirlLearner a(config(), FuzzyCritic::from_file(kAsset), rng);
  Eigen::VectorXd x(3);
  for (int t = 0; t < 30; ++t) {
    x << 0.1 * t, -0.05 * t, 0.3;
    a.step(x, 20.0 - 0.5 * t, -0.5, rng);
  }
  const std::string path = temp("vsgrasp_ckpt_test.txt");
  save_checkpoint(a, path);
  std::mt19937_64 other(99);
  FirlLearner b(config(), FuzzyCritic::from_file(kAsset), other);
  load_checkpoint(b, path);
  const FirlLearnerState sa = a.state(), sb = b.state();
  EXPECT_EQ(sa.weights, sb.weights);
  EXPECT_EQ(sa.y, sb.y);
  EXPECT_EQ(sa.mu, sb.mu);
  EXPECT_EQ(sa.h, sb.h);
  EXPECT_EQ(sa.sensitivities, sb.sensitivities);
  EXPECT_EQ(sa.baseline, sb.baseline);
  EXPECT_EQ(sa.positive_sum, sb.positive_sum);
  EXPECT_EQ(sa.negative_sum, sb.negative_sum);
  EXPECT_EQ(sa.last_sigma, sb.last_sigma);
  EXPECT_EQ(sa.step_count, sb.step_count);
  EXPECT_EQ(sa.has_previous_action, sb.has_previous_action);
  // same RNG stream from here on → identical futures
  std::mt19937_64 ra(5), rb(5);
  for (int t = 0; t < 10; ++t) {
    x << 0.2, -0.1 * t, 0.0;
    a.step(x, 5.0, -0.1, ra);
    b.step(x, 5.0, -0.1, rb);
    ASSERT_EQ(a.outputs(), b.outputs());
  }
  EXPECT_EQ(a.drnn().weights(), b.drnn().weights());
  std::filesystem::remove(path);
}

TEST(Checkpoint, MismatchedOrTruncatedFilesAreRejectedWithLine) {
  std::mt19937_64 rng(1);
  FirlLearner a(config(), FuzzyCritic::from_file(kAsset), rng);
  const std::string path = temp("vsgrasp_ckpt_bad.txt");
  save_checkpoint(a, path);
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  const std::string full = text.str();

  FirlConfig bigger = config();
  bigger.net.n_units = 8;
  FirlLearner b(bigger, FuzzyCritic::from_file(kAsset), rng);
  try {
    load_checkpoint(b, path);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& ex) {
    EXPECT_NE(std::string(ex.what()).find(path + ":5: n_units 7 does not match"), std::string::npos)
        << ex.what();
  }
  const Eigen::MatrixXd w_before = a.drnn().weights();
  std::ofstream(path) << full.substr(0, full.size() / 2);
  EXPECT_THROW(load_checkpoint(a, path), std::runtime_error);
  EXPECT_EQ(a.drnn().weights(), w_before);  // unchanged on failure
  EXPECT_THROW(save_checkpoint(a, "/nonexistent/dir/ckpt.txt"), std::runtime_error);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace vsgrasp::learning
