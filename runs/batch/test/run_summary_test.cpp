// summary.json: a summary that names the success rate's interval, the outcomes, the spreads and what ran
// (the statistics themselves: common/test/statistics_test.cpp).
#include "runs/batch/run_summary.h"

#include <gtest/gtest.h>

namespace vsgrasp::runs {
namespace {

using Json = nlohmann::ordered_json;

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
