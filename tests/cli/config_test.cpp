// `vsgrasp config`: the resolved scenario loads back to the same hash, and the header names the arm's
// top-down reach at the scenario's grasp heights (what workspace.reach_radius_m must lie inside).
// `vsgrasp config --keys` lists every key the reader accepts, one a line.
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <vector>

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

// The dotted keys of a resolved scenario as `vsgrasp config` prints it (block mappings, two spaces a level;
// a key with nothing after its colon is a section).
std::set<std::string> resolved_keys(const std::string& yaml) {
  std::set<std::string> keys;
  std::vector<std::string> path;
  std::istringstream in(yaml);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t indent = line.find_first_not_of(' ');
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    path.resize(indent / 2);
    const std::string key = line.substr(indent, colon - indent);
    if (colon + 1 == line.size()) {
      path.push_back(key);
      continue;
    }
    std::string dotted;
    for (const auto& p : path) dotted += p + ".";
    keys.insert(dotted + key);
  }
  return keys;
}

TEST(CliConfig, KeysListsEveryKeyTheReaderAcceptsOneALine) {
  ScratchDir dir("config_keys");
  // what the reader accepts: every key of a resolved scenario, with the two keys the built-in scenario
  // leaves unset (their defaults depend on the rule) given
  const CliResult resolved = run_cli(dir.path(), {"config", "--set", "controller.firl.max_update_norm=0.01",
                                                  "--set", "controller.firl.credit_delay_steps=1"});
  ASSERT_EQ(resolved.exit_code, 0) << resolved.describe();
  const std::set<std::string> accepted = resolved_keys(resolved.out);
  ASSERT_GT(accepted.size(), 80u) << resolved.out;
  ASSERT_TRUE(accepted.count("motion.speed_mps") && accepted.count("controller.kalman.max_missed_frames"))
      << resolved.out;

  const CliResult listed = run_cli(dir.path(), {"config", "--keys"});
  ASSERT_EQ(listed.exit_code, 0) << listed.describe();
  std::set<std::string> keys;
  std::istringstream in(listed.out);
  for (std::string line; std::getline(in, line);) {
    const std::string key = line.substr(0, line.find(' '));
    EXPECT_TRUE(accepted.count(key)) << "line does not start with a scenario key: " << line;
    EXPECT_TRUE(keys.insert(key).second) << "listed twice: " << key;
  }
  for (const auto& key : accepted) EXPECT_TRUE(keys.count(key)) << "not listed: " << key;
  EXPECT_NE(listed.out.find("motion.speed_mps "), std::string::npos);
  const std::size_t at = listed.out.find("\nmotion.speed_mps ");
  ASSERT_NE(at, std::string::npos);
  const std::string speed = listed.out.substr(at + 1, listed.out.find('\n', at + 1) - at - 1);
  for (const char* part : {" interval ", " m/s ", " default 0.01 ", " range [0, 0.2] "})
    EXPECT_NE(speed.find(part), std::string::npos) << part << " missing from: " << speed;

  // a listing takes no scenario
  const CliResult with_file = run_cli(dir.path(), {"config", "--keys", "--set", "motion.speed_mps=0.02"});
  EXPECT_NE(with_file.exit_code, 0) << with_file.describe();
}

}  // namespace
}  // namespace vsgrasp::tests
