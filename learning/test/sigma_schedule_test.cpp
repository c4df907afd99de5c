// σ of eq. (8) in its three cases, with our reading of the sums.
#include <gtest/gtest.h>

#include <cmath>

#include "learning/sigma_schedule.h"

namespace vsgrasp::learning {
namespace {

TEST(SigmaSchedule, ThreeCasesOfEq8) {
  SigmaSchedule s;
  // r > 0: σ = 1/Σr with S⁺ = 0.5 → 2
  EXPECT_DOUBLE_EQ(s.update(0.5), 1.0 / 0.5);
  // r > 0 again: S⁺ = 0.5 + 0.25 → 1/0.75
  EXPECT_DOUBLE_EQ(s.update(0.25), 1.0 / 0.75);
  // r = 0: σ = 1, sums unchanged
  EXPECT_DOUBLE_EQ(s.update(0.0), 1.0);
  EXPECT_DOUBLE_EQ(s.positive_sum(), 0.75);
  // r < 0: σ = Σ|r| with S⁻ = 0.3 → 0.3; then 0.3 + 0.6 → 0.9
  EXPECT_DOUBLE_EQ(s.update(-0.3), 0.3);
  EXPECT_DOUBLE_EQ(s.update(-0.6), 0.3 + 0.6);
  // back to r > 0: negative history does not enter 1/Σr
  EXPECT_DOUBLE_EQ(s.update(0.25), 1.0 / 1.0);
  EXPECT_DOUBLE_EQ(s.negative_sum(), 0.9);
  s.reset();
  EXPECT_DOUBLE_EQ(s.update(-0.2), 0.2);
}

TEST(SigmaSchedule, LeakAndClip) {
  SigmaSchedule s({0.5, 0.01, 1.0});
  EXPECT_DOUBLE_EQ(s.update(0.5), 1.0);         // 1/0.5 = 2 clipped to 1
  EXPECT_DOUBLE_EQ(s.update(1.0), 1.0 / 1.25);  // S⁺ = 0.5·0.5 + 1
  EXPECT_DOUBLE_EQ(s.update(-4.0), 1.0);        // S⁻ = 4 clipped to 1
  EXPECT_DOUBLE_EQ(s.update(-0.001), 1.0);      // S⁻ = 2.001 → 1
  SigmaSchedule t({1.0, 0.01, 1.0});
  for (int i = 0; i < 500; ++i) t.update(1.0);
  EXPECT_DOUBLE_EQ(t.update(1.0), 0.01);  // 1/501 clipped up to 0.01
  EXPECT_THROW(SigmaSchedule({0.0, 0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(SigmaSchedule({1.0, 2.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(t.update(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace vsgrasp::learning
