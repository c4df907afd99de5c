// Regression of the ground-truth upper bound: `vsgrasp run --controller oracle --episodes 3 --seed 1`
// grasps in every episode (a longer run grasps >= 19/20; 3 keeps CI fast) and summary.json
// carries episodes / successes / success_rate consistent with results.jsonl.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {
namespace {
namespace fs = std::filesystem;

TEST(CliOracle, ThreeEpisodesOfSeed1AllGrasped) {
  ScratchDir dir("oracle");
  const CliResult r = run_cli(
      dir.path(), {"run", "--controller", "oracle", "--episodes", "3", "--seed", "1", "--out", "out"});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  const fs::path out = dir / "out";
  EXPECT_FALSE(fs::exists(dir / "out.partial")) << "staging folder left behind after a complete run";
  const auto summary = nlohmann::json::parse(read_file(out / "summary.json"));
  ASSERT_TRUE(summary.contains("episodes") && summary.contains("successes") &&
              summary.contains("success_rate"))
      << summary.dump(2);
  EXPECT_EQ(summary["episodes"], 3);
  EXPECT_EQ(summary["successes"], 3) << "oracle failed an episode:\n" << read_file(out / "results.jsonl");
  EXPECT_DOUBLE_EQ(summary["success_rate"].get<double>(), 1.0);
  EXPECT_EQ(summary["controller"], "oracle");
  EXPECT_EQ(summary["base_seed"], 1);

  const auto lines = read_lines(out / "results.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  int successes = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    const auto j = nlohmann::json::parse(lines[i]);
    EXPECT_EQ(j["episode"], static_cast<int>(i));
    successes += j["success"].get<bool>();
    EXPECT_EQ(j["success"].get<bool>(), j["outcome"] == "success") << lines[i];
    if (j["success"].get<bool>()) {
      EXPECT_GT(j["time_to_grasp_s"].get<double>(), 0.0) << lines[i];
    }
    EXPECT_TRUE(fs::exists(out / ("episode_000" + std::to_string(i)) / "trajectory.csv"));
  }
  EXPECT_EQ(successes, summary["successes"].get<int>()) << "summary.json disagrees with results.jsonl";

  // manifest.json names every library version this binary was built with
  const auto versions = nlohmann::json::parse(read_file(out / "manifest.json"))["versions"];
  for (const char* lib : {"bullet", "urdfdom", "opencv", "eigen", "fuzzylite", "yaml-cpp", "compiler"})
    EXPECT_FALSE(versions.value(lib, std::string()).empty()) << lib << " in " << versions.dump();
}

}  // namespace
}  // namespace vsgrasp::tests
