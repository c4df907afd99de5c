// Summary statistics: the Wilson interval against published values, quartiles against numpy's default
// (linear interpolation), and the two medians' definitions.
#include "common/statistics.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace vsgrasp {
namespace {

TEST(Statistics, WilsonIntervalMatchesKnownValues) {
  // 95 %: 8 of 10 -> [0.4902, 0.9433]; 0 of 20 -> [0, 0.1611]; 50 of 50 -> [0.9287, 1]
  const auto a = wilson_interval(8, 10), b = wilson_interval(0, 20), c = wilson_interval(50, 50);
  EXPECT_NEAR(a.low, 0.4902, 1e-4);
  EXPECT_NEAR(a.high, 0.9433, 1e-4);
  EXPECT_NEAR(b.low, 0.0, 1e-12);
  EXPECT_NEAR(b.high, 0.1611, 1e-4);
  EXPECT_NEAR(c.low, 0.9287, 1e-4);
  EXPECT_NEAR(c.high, 1.0, 1e-12);
  const auto none = wilson_interval(0, 0);
  EXPECT_EQ(none.low, 0.0);
  EXPECT_EQ(none.high, 1.0);
}

TEST(Statistics, QuartilesInterpolateLikeNumpy) {
  // numpy.percentile([1, 2, 3, 4], [25, 50, 75]) = [1.75, 2.5, 3.25]
  const Quartiles q = quartiles({4, 1, 3, 2});
  EXPECT_DOUBLE_EQ(q.q1, 1.75);
  EXPECT_DOUBLE_EQ(q.median, 2.5);
  EXPECT_DOUBLE_EQ(q.q3, 3.25);
  const Quartiles one = quartiles({7});
  EXPECT_DOUBLE_EQ(one.q1, 7);
  EXPECT_DOUBLE_EQ(one.q3, 7);
  EXPECT_THROW(quartiles({}), std::invalid_argument);
}

TEST(Statistics, MedianOfMiddleTwoAveragesAnEvenSample) {
  EXPECT_DOUBLE_EQ(median_of_middle_two({5, 1, 3}), 3.0);
  EXPECT_DOUBLE_EQ(median_of_middle_two({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(median_of_middle_two({7}), 7.0);
  EXPECT_THROW(median_of_middle_two({}), std::invalid_argument);
}

TEST(Statistics, UpperMedianTakesTheUpperOfTheMiddleTwo) {
  std::vector<double> odd{5, 1, 3}, even{4, 1, 3, 2}, none;
  EXPECT_DOUBLE_EQ(upper_median(odd), 3.0);
  EXPECT_DOUBLE_EQ(upper_median(even), 3.0);
  EXPECT_THROW(upper_median(none), std::invalid_argument);
}

}  // namespace
}  // namespace vsgrasp
