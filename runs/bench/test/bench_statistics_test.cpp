// The bench's statistics against values worked by hand (docs/bench.md).
#include "runs/bench/bench_statistics.h"

#include <gtest/gtest.h>

namespace vsgrasp::runs {
namespace {

std::vector<bool> episodes(int successes, int n) {
  std::vector<bool> e(n, false);
  for (int i = 0; i < successes; ++i) e[i] = true;
  return e;
}

TEST(BenchStatistics, InterquartileMeanDropsAQuarterAtEachEnd) {
  EXPECT_DOUBLE_EQ(interquartile_mean({8, 1, 7, 2, 6, 3, 5, 4}), 4.5);  // mean of 3, 4, 5, 6
  EXPECT_DOUBLE_EQ(interquartile_mean({0, 0.5, 1, 100, -100}), 0.5);    // floor(5/4) = 1 cut each end
  EXPECT_DOUBLE_EQ(interquartile_mean({0.3}), 0.3);
  EXPECT_THROW(interquartile_mean({}), std::invalid_argument);
}

TEST(BenchStatistics, QuantileInterpolatesLikeNumpy) {
  const std::vector<double> s = {1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(sorted_quantile(s, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(sorted_quantile(s, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(sorted_quantile(s, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(sorted_quantile(s, 0.025), 1.075);
}

TEST(BenchStatistics, McNemarExactIsTheTwoSidedBinomialTail) {
  EXPECT_DOUBLE_EQ(mcnemar_exact_p(0, 0), 1.0);
  EXPECT_NEAR(mcnemar_exact_p(5, 0), 2.0 / 32, 1e-15);
  EXPECT_NEAR(mcnemar_exact_p(1, 3), 2.0 * 5 / 16, 1e-15);
  EXPECT_NEAR(mcnemar_exact_p(2, 2), 1.0, 1e-15);
  EXPECT_NEAR(mcnemar_exact_p(10, 0), 2.0 / 1024, 1e-15);
  EXPECT_LT(mcnemar_exact_p(30, 2), 1e-6);
}

TEST(BenchStatistics, ProfileCountsCellsAtOrAboveEachThreshold) {
  EXPECT_EQ(performance_profile({0.2, 0.5, 1.0}, {0.0, 0.5, 0.9, 1.0}),
            (std::vector<double>{1, 2.0 / 3, 1.0 / 3, 1.0 / 3}));
}

TEST(BenchStatistics, BootstrapOfCertainCellsHasNoWidth) {
  const Scores s = bootstrap_scores({episodes(10, 10), episodes(0, 10)}, 200, 1);
  EXPECT_DOUBLE_EQ(s.mean.mean, 0.5);
  EXPECT_DOUBLE_EQ(s.mean.low, 0.5);
  EXPECT_DOUBLE_EQ(s.mean.high, 0.5);
}

TEST(BenchStatistics, BootstrapIntervalHoldsThePointAndIsSeeded) {
  const CellOutcomes cells = {episodes(30, 50), episodes(45, 50), episodes(10, 50)};
  const Scores a = bootstrap_scores(cells, 2000, 7), b = bootstrap_scores(cells, 2000, 7);
  const Scores c = bootstrap_scores(cells, 2000, 8);
  EXPECT_DOUBLE_EQ(a.mean.mean, (0.6 + 0.9 + 0.2) / 3);
  EXPECT_LT(a.mean.low, a.mean.mean);
  EXPECT_GT(a.mean.high, a.mean.mean);
  // the standard error of the mean of three rates, each sqrt(p(1-p)/50): about 0.034, so +-1.96 se
  EXPECT_NEAR(a.mean.high - a.mean.low, 2 * 1.96 * 0.0341, 0.015);
  EXPECT_EQ(a.mean.low, b.mean.low);
  EXPECT_EQ(a.iqm.high, b.iqm.high);
  EXPECT_NE(a.mean.low, c.mean.low);
}

TEST(BenchStatistics, PairedBootstrapOfOneControllerAgainstItselfIsZero) {
  const CellOutcomes cells = {episodes(30, 50), episodes(45, 50)};
  const PairedComparison p = paired_bootstrap(cells, cells, 500, 1);
  EXPECT_DOUBLE_EQ(p.difference.low, 0.0);
  EXPECT_DOUBLE_EQ(p.difference.high, 0.0);
  EXPECT_DOUBLE_EQ(p.probability_of_improvement.mean, 0.5);
}

TEST(BenchStatistics, PairedBootstrapSeesAConsistentImprovement) {
  // a grasps every episode b grasps, and 10 more per cell
  const CellOutcomes a = {episodes(40, 50), episodes(35, 50)}, b = {episodes(30, 50), episodes(25, 50)};
  const PairedComparison p = paired_bootstrap(a, b, 2000, 3);
  EXPECT_DOUBLE_EQ(p.difference.mean, 0.2);
  EXPECT_GT(p.difference.low, 0.1);
  EXPECT_DOUBLE_EQ(p.probability_of_improvement.mean, 0.6);
  EXPECT_THROW(paired_bootstrap(a, {episodes(1, 50)}, 10, 1), std::invalid_argument);
}

}  // namespace
}  // namespace vsgrasp::runs
