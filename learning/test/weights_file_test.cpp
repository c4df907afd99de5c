// Weights files: save → load is bit-exact, a frozen learner takes no update and adds no noise, and a file
// of another shape, a truncated file or a missing one is refused with a message naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "learning/weights_file.h"

namespace vsgrasp::learning {
namespace {

const std::string kAsset = std::string(VSGRASP_ASSETS_DIR) + "/critic/firl_critic.fll";

FirlConfig config(int units = 7, LearningRule rule = LearningRule::kSrv) {
  FirlConfig c;
  c.net = {units, 3, 2, Activation::kTanh, InputCoupling::kWeighted};
  c.rule = rule;
  c.sigma_from_eq8 = false;
  return c;
}

std::string temp(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }

void train_a_little(FirlLearner& l, std::mt19937_64& rng) {
  Eigen::VectorXd x(3);
  for (int t = 0; t < 40; ++t) {
    x << 0.1 * t, -0.05 * t, 0.3;
    l.step(x, 20.0 - 0.4 * t, -0.4, rng);
  }
}

TEST(WeightsFile, RoundTripIsBitExact) {
  std::mt19937_64 rng(3);
  FirlLearner a(config(), FuzzyCritic::from_file(kAsset), rng);
  train_a_little(a, rng);
  const std::string path = temp("vsgrasp_weights_test.weights");
  save_weights(weights_of(a), path);
  const FirlWeights w = load_weights(path);
  std::mt19937_64 other(77);
  FirlLearner b(config(), FuzzyCritic::from_file(kAsset), other);
  apply_weights(w, b, path);
  EXPECT_EQ(a.drnn().weights(), b.drnn().weights());  // exact, not approximately
  EXPECT_EQ(a.state().baseline, b.state().baseline);
  EXPECT_EQ(a.step_count(), b.step_count());
  std::filesystem::remove(path);
}

TEST(WeightsFile, FrozenLearnerKeepsWeightsAndEmitsTheMeanAction) {
  std::mt19937_64 rng(5);
  FirlConfig c = config();
  c.frozen = true;
  FirlLearner l(c, FuzzyCritic::from_file(kAsset), rng);
  const Eigen::MatrixXd before = l.drnn().weights();
  train_a_little(l, rng);
  EXPECT_EQ(l.drnn().weights(), before);
  EXPECT_EQ(l.drnn().y(), l.drnn().mu());  // σ = 0: no exploration noise
}

TEST(WeightsFile, OtherShapeIsRefusedNamingBothShapes) {
  std::mt19937_64 rng(1);
  FirlLearner small(config(7), FuzzyCritic::from_file(kAsset), rng);
  FirlLearner paper(config(9, LearningRule::kPaper), FuzzyCritic::from_file(kAsset), rng);
  const std::string path = temp("vsgrasp_weights_shape.weights");
  save_weights(weights_of(small), path);
  try {
    apply_weights(load_weights(path), paper, path);
    FAIL() << "a 7-unit srv file was accepted by a 9-unit paper learner";
  } catch (const WeightsFileError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("rule srv, tanh, weighted inputs, 7 units"), std::string::npos) << m;
    EXPECT_NE(m.find("rule paper, tanh, weighted inputs, 9 units"), std::string::npos) << m;
  }
  std::filesystem::remove(path);
}

TEST(WeightsFile, TruncatedAndMissingFilesNameTheFileAndLine) {
  std::mt19937_64 rng(1);
  FirlLearner l(config(), FuzzyCritic::from_file(kAsset), rng);
  const std::string path = temp("vsgrasp_weights_trunc.weights");
  save_weights(weights_of(l), path);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  try {
    load_weights(path);
    FAIL() << "a truncated file was accepted";
  } catch (const WeightsFileError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  EXPECT_THROW(load_weights(temp("vsgrasp_no_such.weights")), WeightsFileError);
}

}  // namespace
}  // namespace vsgrasp::learning
