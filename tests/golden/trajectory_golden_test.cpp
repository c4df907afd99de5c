// Trajectory regression for every controller: episode 0 of seed 1 on paper.yaml and fast.yaml for the
// oracle, ibvs (feed-forward and plain) and firl (shipped srv weights, frozen), every 10th row of the
// physics, command, phase, perception and control columns (golden_table.h), against tests/golden/*.csv.
// Tolerances per column (golden_columns()); a failure names the first diverging column, row and time and
// prints the regenerate command. Closed-loop trajectories depend on the rendered images: on another GL
// renderer than the golden's they are not comparable and those cases say so and skip; the oracle's
// trajectory does not depend on images and is compared everywhere.
// Regenerate (intended behaviour change): VSGRASP_REGENERATE_GOLDEN=1 ctest --test-dir build -R '^Golden'
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "common/provenance.h"
#include "tests/golden/golden_table.h"
#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {
namespace {
namespace fs = std::filesystem;

constexpr int kEvery = 10;
const std::string kRegenerate =
    "VSGRASP_REGENERATE_GOLDEN=1 ctest --test-dir <build> -R '^Controllers/Golden'";

struct GoldenCase {
  std::string name;  // tests/golden/<name>.csv
  std::string scenario;
  std::vector<std::string> args;
  bool image_driven = true;
};
void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

std::string scenario_path(const std::string& s) {
  return std::string(VSGRASP_ASSETS_DIR) + "/scenarios/" + s;
}

struct Episode {
  CliResult result;
  GoldenTable table;
};

Episode run_case(const ScratchDir& dir, const GoldenCase& c, const std::string& scenario) {
  std::vector<std::string> args = {"run",    "--scenario", scenario, "--episodes", "1",
                                   "--seed", "1",          "--out",  "out"};
  args.insert(args.end(), c.args.begin(), c.args.end());
  Episode e;
  e.result = run_cli(dir.path(), args);
  if (e.result.exit_code == 0)
    e.table = reduce_trajectory(dir / "out" / "episode_0000" / "trajectory.csv", kEvery);
  e.table.provenance["command"] = "vsgrasp";
  for (std::size_t i = 0; i < args.size(); ++i)
    e.table.provenance["command"] += " " + (args[i] == scenario ? "assets/scenarios/" + c.scenario : args[i]);
  return e;
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, TrajectoryMatchesGoldenCopy) {
  const GoldenCase& c = GetParam();
  ScratchDir dir("golden");
  Episode now = run_case(dir, c, scenario_path(c.scenario));
  ASSERT_EQ(now.result.exit_code, 0) << now.result.describe();
  const std::string renderer = gl_renderer_from_log(now.result.err);
  const fs::path golden = fs::path(VSGRASP_GOLDEN_DIR) / (c.name + ".csv");

  const char* regen = std::getenv("VSGRASP_REGENERATE_GOLDEN");
  if (regen && std::string(regen) == "1") {
    now.table.provenance["commit"] =
        vsgrasp::source_commit("tests/golden");  // the goldens themselves excluded
    now.table.provenance["gl_renderer"] = renderer;
    now.table.provenance["gl_version"] = gl_version_from_log(now.result.err);
    now.table.provenance["compiler"] = VSGRASP_GOLDEN_COMPILER;
    now.table.provenance["tolerances"] =
        "time 1e-9 s; q, cmd, opening, cube, tcp 1e-6; pixels 1e-4 px; phase, face exact";
    write_golden(golden, now.table);
    GTEST_SKIP() << "regenerated " << golden << " (" << now.table.rows.size()
                 << " rows); review and commit it";
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; create it with: " << kRegenerate;
  GoldenTable want = read_golden(golden);
  if (c.image_driven && want.provenance["gl_renderer"] != renderer) {
    GTEST_SKIP() << c.name << ": the golden was recorded with GL renderer '" << want.provenance["gl_renderer"]
                 << "', this machine renders with '" << renderer
                 << "'. Image-driven trajectories (detected corners, and everything the controller does with "
                    "them) are only comparable on the same renderer; the oracle goldens are still compared.";
  }
  const GoldenDiff d = compare_golden(want, now.table);
  EXPECT_EQ(d.diverged_values, 0) << c.name << ": trajectory diverged from " << golden << " at " << d.first
                                  << "; " << d.diverged_values
                                  << " values differ. If the change is intended, "
                                  << "regenerate: " << kRegenerate;
  EXPECT_FALSE(d.length_differs) << c.name << ": " << d.first << ". If intended, regenerate: " << kRegenerate;
}

INSTANTIATE_TEST_SUITE_P(
    Controllers, Golden,
    ::testing::Values(
        GoldenCase{"oracle_paper_seed1", "paper.yaml", {"--controller", "oracle"}, false},
        GoldenCase{"oracle_fast_seed1", "fast.yaml", {"--controller", "oracle"}, false},
        GoldenCase{"ibvs_feedforward_paper_seed1", "paper.yaml", {"--controller", "ibvs"}},
        GoldenCase{"ibvs_feedforward_fast_seed1", "fast.yaml", {"--controller", "ibvs"}},
        GoldenCase{"ibvs_plain_paper_seed1", "paper.yaml", {"--controller", "ibvs", "--predictor", "none"}},
        GoldenCase{"ibvs_plain_fast_seed1", "fast.yaml", {"--controller", "ibvs", "--predictor", "none"}},
        GoldenCase{"firl_srv_frozen_paper_seed1", "paper.yaml", {"--controller", "firl", "--freeze"}},
        GoldenCase{"firl_srv_frozen_fast_seed1", "fast.yaml", {"--controller", "firl", "--freeze"}}));

// The goldens catch a real change: the ibvs gain 5 % higher (a scenario override) must fail the comparison.
TEST(GoldenSensitivity, FivePercentIbvsGainChangeFailsTheComparison) {
  ScratchDir dir("golden_gain");
  const fs::path golden = fs::path(VSGRASP_GOLDEN_DIR) / "ibvs_feedforward_paper_seed1.csv";
  ASSERT_TRUE(fs::exists(golden)) << golden;
  GoldenTable want = read_golden(golden);
  {
    std::ofstream s(dir / "gain.yaml");
    s << std::ifstream(scenario_path("paper.yaml")).rdbuf() << "controller:\n  gain_per_s: 5.25\n";
  }
  const GoldenCase c{"ibvs_gain", "paper.yaml", {"--controller", "ibvs"}};
  const Episode now = run_case(dir, c, (dir / "gain.yaml").string());
  ASSERT_EQ(now.result.exit_code, 0) << now.result.describe();
  if (want.provenance["gl_renderer"] != gl_renderer_from_log(now.result.err))
    GTEST_SKIP() << "golden recorded on another GL renderer (" << want.provenance["gl_renderer"] << ")";
  const GoldenDiff d = compare_golden(want, now.table);
  EXPECT_GT(d.diverged_values, 0) << "a 5 % gain change left the whole trajectory within the tolerances";
  EXPECT_NE(d.first.find("column"), std::string::npos) << d.first;
}

}  // namespace
}  // namespace vsgrasp::tests
