// summary.json statistics: the Wilson interval against published values, quartiles against numpy's
// default (linear interpolation), and a summary that names the interval and the spreads.
#include "runs/run_summary.h"

#include <gtest/gtest.h>

namespace vsgrasp::runs {
namespace {

using Json = nlohmann::ordered_json;

TEST(RunSummary, WilsonIntervalMatchesKnownValues) {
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

TEST(RunSummary, QuartilesInterpolateLikeNumpy) {
  // numpy.percentile([1, 2, 3, 4], [25, 50, 75]) = [1.75, 2.5, 3.25]
  const Quartiles q = quartiles({4, 1, 3, 2});
  EXPECT_DOUBLE_EQ(q.q1, 1.75);
  EXPECT_DOUBLE_EQ(q.median, 2.5);
  EXPECT_DOUBLE_EQ(q.q3, 3.25);
  const Quartiles one = quartiles({7});
  EXPECT_DOUBLE_EQ(one.q1, 7);
  EXPECT_DOUBLE_EQ(one.q3, 7);
}

TEST(RunSummary, SummaryHasIntervalHistogramAndSpreads) {
  const Json header = {{"controller", "ibvs"}};
  std::vector<Json> results;
  for (int i = 0; i < 4; ++i)
    results.push_back({{"episode", i},
                       {"success", i != 2},
                       {"outcome", i != 2 ? "success" : "target_lost"},
                       {"sim_time_s", 5.0},
                       {"time_to_grasp_s", i != 2 ? Json(1.0 + i) : Json()},
                       {"median_tracking_err_px", 0.5 * (i + 1)},
                       {"draws", i + 1},
                       {"heading_rad", i * 1.6}});
  const Json s = summarise(header, results);
  EXPECT_EQ(s["episodes"], 4);
  EXPECT_EQ(s["successes"], 3);
  EXPECT_EQ(s["outcomes"]["target_lost"], 1);
  EXPECT_NEAR(s["success_rate_wilson95"]["low"].get<double>(), wilson_interval(3, 4).low, 1e-15);
  EXPECT_EQ(s["time_to_grasp_s"]["n"], 3);  // successes only
  EXPECT_DOUBLE_EQ(s["time_to_grasp_s"]["median"].get<double>(), 2.0);
  EXPECT_EQ(s["tracking_err_px"]["n"], 4);
  EXPECT_DOUBLE_EQ(s["tracking_err_px"]["q3"].get<double>(), 1.625);
  EXPECT_DOUBLE_EQ(s["sim_time_s"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(s["draws_per_episode"]["mean"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(s["draws_per_episode"]["max"].get<double>(), 4.0);
  // headings 0, 91.7, 183.3, 275 degrees: bins 0, 3, 6, 9 of 30 degrees
  EXPECT_EQ(s["heading_deg_histogram"]["counts"], Json({1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0}));
}

}  // namespace
}  // namespace vsgrasp::runs
