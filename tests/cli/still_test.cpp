// `vsgrasp run --controller still`, the null baseline: the arm holds its starting pose and the gripper
// stays open, so the judge awards nothing and every episode ends at the timeout.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {
namespace {

TEST(CliStill, HoldsThePoseAndEveryEpisodeTimesOut) {
  ScratchDir dir("still");
  const CliResult r = run_cli(dir.path(), {"run", "--controller", "still", "--episodes", "2", "--seed", "1",
                                           "--set", "episode_timeout_s=2", "--out", "out"});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  const auto summary = nlohmann::json::parse(read_file(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["controller"], "still");
  EXPECT_EQ(summary["successes"], 0);
  EXPECT_EQ(summary["outcomes"]["timeout"], 2) << summary.dump(2);
  EXPECT_FALSE(summary.contains("predictor")) << "the still kind uses no predictor";

  // every logged joint position stays within 1 mrad of the first row's
  const auto rows = read_lines(dir / "out" / "episode_0000" / "trajectory.csv");
  ASSERT_GT(rows.size(), 50u);
  const auto fields = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) out.push_back(f);
    return out;
  };
  const auto header = fields(rows[0]);
  std::vector<std::size_t> q_columns;
  for (std::size_t i = 0; i < header.size(); ++i)
    for (const char* q : {"q1_rad", "q2_rad", "q3_rad", "q4_rad", "q5_rad"})
      if (header[i] == q) q_columns.push_back(i);
  ASSERT_EQ(q_columns.size(), 5u) << rows[0];
  const auto first = fields(rows[1]);
  for (std::size_t k = 2; k < rows.size(); ++k) {
    const auto row = fields(rows[k]);
    for (const std::size_t c : q_columns)
      ASSERT_NEAR(std::stod(row[c]), std::stod(first[c]), 1e-3) << header[c] << " at row " << k;
  }
}

TEST(CliStill, RefusesTheLearnerFlags) {
  ScratchDir dir("still_flags");
  const CliResult r = run_cli(dir.path(), {"run", "--controller", "still", "--freeze", "--out", "out"});
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_NE(
      r.err.find("--weights, --freeze and --rule apply to --controller firl only (got --controller still)"),
      std::string::npos)
      << r.describe();
}

}  // namespace
}  // namespace vsgrasp::tests
