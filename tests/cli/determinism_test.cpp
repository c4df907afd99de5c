// Reproducibility of `vsgrasp run` as documented (docs/design.md §3, `--first-episode` help): the same
// seed gives byte-identical results.jsonl, summary.json and trajectory.csv files; another seed gives other
// episodes; episode seeds depend only on (base seed, index), so splitting a run over processes gives the
// same result lines as one run. Oracle controller, 1–3 episodes each, to keep the suite fast.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> run_args(const std::string& out, int episodes, int first, int seed) {
  return {"run",
          "--controller",
          "oracle",
          "--episodes",
          std::to_string(episodes),
          "--first-episode",
          std::to_string(first),
          "--seed",
          std::to_string(seed),
          "--out",
          out};
}

/// Runs and asserts success; returns the output folder.
fs::path run_ok(const ScratchDir& dir, const std::string& out, int episodes, int first, int seed) {
  const CliResult r = run_cli(dir.path(), run_args(out, episodes, first, seed));
  EXPECT_EQ(r.exit_code, 0) << r.describe();
  return dir / out;
}

TEST(CliDeterminism, SameSeedGivesByteIdenticalOutputs) {
  ScratchDir dir("determinism");
  const fs::path a = run_ok(dir, "a", 2, 0, 1);
  const fs::path b = run_ok(dir, "b", 2, 0, 1);
  ASSERT_FALSE(HasFailure());
  const auto files_a = list_files(a), files_b = list_files(b);
  ASSERT_EQ(files_a, files_b) << "the two runs wrote different sets of files";
  for (const std::string f :
       {"results.jsonl", "summary.json", "episode_0000/trajectory.csv", "episode_0001/trajectory.csv"}) {
    ASSERT_TRUE(fs::exists(a / f)) << f << " missing in " << a;
  }
  int compared = 0;
  for (const auto& f : files_a) {
    if (!reproducible_output(f)) continue;
    EXPECT_TRUE(read_file(a / f) == read_file(b / f)) << f << " differs between two runs with seed 1";
    ++compared;
  }
  EXPECT_GE(compared, 4);
  EXPECT_EQ(read_lines(a / "results.jsonl").size(), 2u);
}

TEST(CliDeterminism, DifferentSeedGivesDifferentEpisodes) {
  ScratchDir dir("seeds");
  const fs::path one = run_ok(dir, "seed1", 1, 0, 1);
  const fs::path two = run_ok(dir, "seed2", 1, 0, 2);
  ASSERT_FALSE(HasFailure());
  const auto r1 = nlohmann::json::parse(read_lines(one / "results.jsonl").at(0));
  const auto r2 = nlohmann::json::parse(read_lines(two / "results.jsonl").at(0));
  EXPECT_NE(r1["seed"], r2["seed"]);
  EXPECT_NE(r1["cube_start_xy_m"], r2["cube_start_xy_m"]) << "seed 2 drew the same cube start as seed 1";
  EXPECT_NE(r1["heading_rad"], r2["heading_rad"]);
  EXPECT_FALSE(read_file(one / "episode_0000/trajectory.csv") ==
               read_file(two / "episode_0000/trajectory.csv"))
      << "seed 1 and seed 2 produced the same trajectory";
}

TEST(CliDeterminism, SplitOverProcessesMatchesOneRun) {
  ScratchDir dir("split");
  const fs::path whole = run_ok(dir, "whole", 3, 0, 1);
  const fs::path first = run_ok(dir, "first", 2, 0, 1);
  const fs::path second = run_ok(dir, "second", 1, 2, 1);
  ASSERT_FALSE(HasFailure());
  const auto lines_whole = read_lines(whole / "results.jsonl");
  auto lines_split = read_lines(first / "results.jsonl");
  for (const auto& l : read_lines(second / "results.jsonl")) lines_split.push_back(l);
  ASSERT_EQ(lines_whole.size(), 3u);
  ASSERT_EQ(lines_split.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(lines_split[i], lines_whole[i]) << "result line of episode " << i << " depends on the split";
    EXPECT_EQ(nlohmann::json::parse(lines_whole[i])["episode"], static_cast<int>(i));
  }
  // the split run names its episode folders by their global index, and their logs match too
  EXPECT_TRUE(fs::exists(second / "episode_0002/trajectory.csv"));
  EXPECT_FALSE(fs::exists(second / "episode_0000"));
  for (const auto& [part, ep] :
       {std::pair{first, "episode_0000"}, {first, "episode_0001"}, {second, "episode_0002"}}) {
    EXPECT_TRUE(read_file(part / ep / "trajectory.csv") == read_file(whole / ep / "trajectory.csv"))
        << ep << "/trajectory.csv depends on the split";
  }
  const auto summary = nlohmann::json::parse(read_file(second / "summary.json"));
  EXPECT_EQ(summary["first_episode"], 2);
  EXPECT_EQ(summary["episodes"], 1);
}

// Image-driven controllers (ibvs; firl learning on-line with its exploration noise): two runs give
// byte-identical outputs, and splitting the run over processes gives the same result lines and logs.
class CliClosedLoopDeterminism : public ::testing::TestWithParam<std::string> {};

TEST_P(CliClosedLoopDeterminism, TwoRunsAndASplitAreByteIdentical) {
  ScratchDir dir("cl_determinism");
  const auto run = [&](const std::string& out, int episodes, int first) {
    const CliResult r = run_cli(dir.path(), {"run", "--controller", GetParam(), "--scenario",
                                             std::string(VSGRASP_ASSETS_DIR) + "/scenarios/fast.yaml",
                                             "--episodes", std::to_string(episodes), "--first-episode",
                                             std::to_string(first), "--seed", "7", "--out", out});
    EXPECT_EQ(r.exit_code, 0) << r.describe();
    return dir / out;
  };
  const fs::path a = run("a", 2, 0), b = run("b", 2, 0), second = run("second", 1, 1);
  ASSERT_FALSE(HasFailure());
  int compared = 0;
  for (const auto& f : list_files(a)) {
    if (!reproducible_output(f) || fs::path(f).extension() == ".png") continue;
    EXPECT_TRUE(read_file(a / f) == read_file(b / f))
        << f << " differs between two " << GetParam() << " runs";
    ++compared;
  }
  EXPECT_GE(compared, 4);
  EXPECT_EQ(read_lines(a / "results.jsonl").at(1), read_lines(second / "results.jsonl").at(0))
      << "episode 1's result depends on the split";
  EXPECT_TRUE(read_file(a / "episode_0001/trajectory.csv") ==
              read_file(second / "episode_0001/trajectory.csv"))
      << "episode 1's trajectory depends on the split";
}

INSTANTIATE_TEST_SUITE_P(Controllers, CliClosedLoopDeterminism, ::testing::Values("ibvs", "firl"));

}  // namespace
}  // namespace vsgrasp::tests
