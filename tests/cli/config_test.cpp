// `vsgrasp config`: the resolved scenario loads back to the same hash, and the header names the arm's
// top-down reach at the scenario's grasp heights (what workspace.reach_radius_m must lie inside).
#include <gtest/gtest.h>

#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {
namespace {

TEST(CliConfig, ResolvedScenarioLoadsBackAndNamesTheArmsReach) {
  ScratchDir dir("config");
  const std::string paper = std::string(VSGRASP_ASSETS_DIR) + "/scenarios/paper.yaml";
  const CliResult first = run_cli(dir.path(), {"config", paper});
  ASSERT_EQ(first.exit_code, 0) << first.describe();
  EXPECT_NE(first.out.find("# the arm's top-down reach at these grasp heights: 0.35-0.562 m"),
            std::string::npos)
      << first.out.substr(0, 300);
  write_file(dir / "resolved.yaml", first.out);
  const CliResult again = run_cli(dir.path(), {"config", "resolved.yaml"});
  ASSERT_EQ(again.exit_code, 0) << again.describe();
  const auto hash_of = [](const std::string& out) { return out.substr(out.find(", hash "), 24); };
  EXPECT_EQ(hash_of(again.out), hash_of(first.out));

  // a higher approach pulls the outer end in: the wrist point reaches less far at the pre-grasp height
  const CliResult high = run_cli(dir.path(), {"config", paper, "--set", "grasp.approach_height_m=0.2"});
  ASSERT_EQ(high.exit_code, 0) << high.describe();
  EXPECT_NE(high.out.find("reach at these grasp heights: 0.35-0.532 m"), std::string::npos)
      << high.out.substr(0, 300);
}

}  // namespace
}  // namespace vsgrasp::tests
