// Weights files: save → load is bit-exact (adapter settings included), a version 1 file still loads, a
// frozen learner takes no update and adds no noise, and a file of another shape, a truncated file, a bad
// adapter block or a missing file is refused with a message naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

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

TEST(WeightsFile, AdapterSettingsRoundTripAndVersionOneFilesLoadWithoutThem) {
  std::mt19937_64 rng(4);
  FirlLearner a(config(), FuzzyCritic::from_file(kAsset), rng);
  train_a_little(a, rng);
  FirlWeights w = weights_of(a);
  w.adapter = {{"input_scale_px", 2.0}, {"output_speed_fraction", 0.1 + 0.15}};
  const std::string path = temp("vsgrasp_weights_adapter.weights");
  save_weights(w, path);
  EXPECT_EQ(load_weights(path).adapter, w.adapter);  // exact doubles
  // the same file as version 1 wrote it: no adapter block
  std::ifstream in(path);
  std::ostringstream v1;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("vsgrasp-firl-weights", 0) == 0) line = "vsgrasp-firl-weights 1";
    if (line.rfind("adapter", 0) == 0 || line.rfind("input_scale_px", 0) == 0 ||
        line.rfind("output_speed_fraction", 0) == 0)
      continue;
    v1 << line << '\n';
  }
  in.close();
  std::ofstream(path) << v1.str();
  const FirlWeights old = load_weights(path);
  EXPECT_TRUE(old.adapter.empty());
  EXPECT_EQ(old.weights, w.weights);
  std::filesystem::remove(path);
}

TEST(WeightsFile, BadAdapterBlockOrUnknownVersionIsRefusedNamingTheLine) {
  std::mt19937_64 rng(2);
  FirlLearner l(config(), FuzzyCritic::from_file(kAsset), rng);
  FirlWeights w = weights_of(l);
  w.adapter = {{"input_scale_px", 2.0}};
  const std::string path = temp("vsgrasp_weights_bad_adapter.weights");
  save_weights(w, path);
  std::ifstream in(path);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const auto refused = [&](const std::string& from, const std::string& to, const std::string& expect) {
    std::string text = good;
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(path) << text;
    try {
      load_weights(path);
      ADD_FAILURE() << "accepted with '" << to << "'";
    } catch (const WeightsFileError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(path + ":"), std::string::npos) << m;
      EXPECT_NE(m.find(expect), std::string::npos) << m;
    }
  };
  refused("input_scale_px 0x1p+1", "input_scale_px nan", "not finite");
  refused("input_scale_px 0x1p+1", "input_scale_px", "expected '<name> <number>'");
  refused("adapter 1", "adapter -1", "out of range");
  refused("vsgrasp-firl-weights 2", "vsgrasp-firl-weights 3", "expected 1..2");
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
