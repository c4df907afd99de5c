// `vsgrasp bench` as researchers run it: bench.json and every run folder the same with --jobs 1 and 2,
// as 4 shards merged, and killed with SIGKILL at a random point then resumed; bad input (a suite key, a
// cell `config` would refuse, a split, a resumed folder of another suite, a report over mixed folders)
// exits 2 naming the file, cell and key, and writes nothing. Benches of different controllers joined by
// `vsgrasp merge` equal one bench of all; joining benches of two suites, a shared controller or an unfinished
// bench is refused.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "tests/support/background_run.h"

namespace vsgrasp::tests {
namespace {
namespace fs = std::filesystem;

std::string paper_yaml() {
  return fs::absolute(fs::path(VSGRASP_SOURCE_DIR) / "assets/scenarios/paper.yaml").string();
}

/// Two cells of paper.yaml, 4 test episodes each; `extra` is appended to the second cell.
std::string suite_text(const std::string& extra = "", int seed = 31) {
  const std::string paper = paper_yaml();
  return "name: bench-test\nversion: 1\nsplits:\n  dev: {seed: 7, episodes: 2}\n  test: {seed: " +
         std::to_string(seed) +
         ", episodes: 4}\nset: [episode_timeout_s=12]\ncells:\n"
         "  - name: slow\n    scenario: " +
         paper + "\n  - name: quick\n    scenario: " + paper + "\n    set: [motion.speed_mps=0.03]\n" + extra;
}

std::vector<std::string> bench_args(const std::string& out, const std::vector<std::string>& extra = {},
                                    const std::string& controllers = "ibvs,oracle") {
  std::vector<std::string> a = {"bench", "suite.yaml", "--controllers", controllers, "--out", out, "--quiet"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

class CliBench : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir("bench");
    write_file(dir_->path() / "suite.yaml", suite_text());
    const CliResult r = run_cli(dir_->path(), bench_args("reference"));
    ASSERT_EQ(r.exit_code, 0) << r.describe();
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path reference() { return dir_->path() / "reference"; }
  static ScratchDir* dir_;
};
ScratchDir* CliBench::dir_ = nullptr;

TEST_F(CliBench, BenchJsonHoldsEveryCellAndPair) {
  const auto bench = nlohmann::json::parse(read_file(reference() / "bench.json"));
  EXPECT_EQ(bench["suite"]["name"], "bench-test");
  EXPECT_EQ(bench["capped"], false);
  ASSERT_EQ(bench["cells"].size(), 2u);
  EXPECT_EQ(bench["controllers"]["oracle"]["cells"]["quick"]["episodes"], 4);
  ASSERT_EQ(bench["pairs"].size(), 1u);
  EXPECT_EQ(bench["pairs"][0]["a"], "ibvs");
  const auto manifest = nlohmann::json::parse(read_file(reference() / "cells/slow/ibvs/manifest.json"));
  EXPECT_EQ(manifest["bench"]["suite"]["hash"], bench["suite"]["hash"]) << "each run folder names its suite";
  EXPECT_TRUE(fs::exists(reference() / "cells/slow/ibvs/episode_0000/fig7.png"));
}

TEST_F(CliBench, TwoJobsWriteTheBytesOfOneJob) {
  const CliResult r = run_cli(dir_->path(), bench_args("two", {"--jobs", "2"}));
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  expect_same_run(reference(), dir_->path() / "two", "bench --jobs 2 vs --jobs 1");
}

TEST_F(CliBench, FourShardsMergedEqualTheUnshardedBench) {
  std::vector<std::string> merge = {"merge", "merged"};
  for (int i = 0; i < 4; ++i) {
    std::string shard = "s", of = std::to_string(i);  // += : GCC 12's -Wrestrict is wrong about "s" + ...
    shard += of;
    of += "/4";
    const CliResult r = run_cli(dir_->path(), bench_args(shard, {"--shard", of}));
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    EXPECT_FALSE(fs::exists(dir_->path() / shard / "bench.json")) << "a shard has no score of its own";
    merge.push_back(shard);
  }
  const CliResult m = run_cli(dir_->path(), merge);
  ASSERT_EQ(m.exit_code, 0) << m.describe();
  expect_same_run(reference(), dir_->path() / "merged", "4 bench shards merged vs the unsharded bench");
}

TEST_F(CliBench, KilledAtARandomPointAndResumedEqualsTheUninterruptedBench) {
  std::random_device device;
  const int delay_ms = 500 + static_cast<int>(device() % 4000);  // the bench takes ~6-10 s
  std::string trace = "killed after ";
  trace += std::to_string(delay_ms) + " ms";
  SCOPED_TRACE(trace);
  {
    BackgroundRun run(dir_->path(), bench_args("killed", {"--jobs", "2"}));
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(-run.pid(), SIGKILL);  // the bench and its workers: a process group of its own
    run.wait();
  }
  const CliResult resumed = run_cli(dir_->path(), bench_args("killed", {"--resume", "killed"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.describe();
  expect_same_run(reference(), dir_->path() / "killed", "killed + --resume vs the uninterrupted bench");
}

TEST_F(CliBench, BenchesOfDifferentControllersJoinedEqualOneBenchOfAll) {
  for (const char* controller : {"ibvs", "oracle"}) {
    const CliResult r = run_cli(dir_->path(), bench_args(std::string("only_") + controller, {}, controller));
    ASSERT_EQ(r.exit_code, 0) << r.describe();
  }
  const CliResult m = run_cli(dir_->path(), {"merge", "joined", "only_ibvs", "only_oracle"});
  ASSERT_EQ(m.exit_code, 0) << m.describe();
  expect_same_run(reference(), dir_->path() / "joined", "ibvs and oracle benched apart, joined");
  const auto manifest = nlohmann::json::parse(read_file(dir_->path() / "joined/bench_manifest.json"));
  EXPECT_EQ(manifest["joined_from"].size(), 2u) << "the joined manifest names its benches";
  EXPECT_EQ(manifest["identity"]["controllers"], nlohmann::json::array({"ibvs", "oracle"}));
}

class CliBenchBadInput : public ::testing::Test {
 protected:
  ScratchDir dir{"bench_bad"};
  /// Runs the bench on `suite`; expects exit 2, every `words` in stderr, and no output folder.
  void expect_refused(const std::string& suite, const std::vector<std::string>& extra,
                      const std::vector<std::string>& words, const std::string& controllers = "ibvs,oracle") {
    write_file(dir / "suite.yaml", suite);
    const CliResult r = run_cli(dir.path(), bench_args("out", extra, controllers));
    EXPECT_EQ(r.exit_code, 2) << r.describe();
    for (const auto& w : words)
      EXPECT_NE(r.err.find(w), std::string::npos) << "'" << w << "' in " << r.describe();
    EXPECT_FALSE(fs::exists(dir / "out")) << "nothing written: " << r.describe();
  }
};

TEST_F(CliBenchBadInput, AnUnknownSuiteKey) {
  expect_refused(suite_text("    colour: red\n"), {}, {"suite.yaml:", "cells[1].colour", "unknown key"});
}

TEST_F(CliBenchBadInput, ACellConfigWouldRefuse) {
  expect_refused(
      suite_text("  - name: broken\n    scenario: " + paper_yaml() + "\n    set: [camera.rate_hz=900]\n"), {},
      {"suite.yaml", "cell 'broken'", "camera.rate_hz"});
}

TEST_F(CliBenchBadInput, ASplitTheSuiteLacks) {
  expect_refused(suite_text(), {"--split", "holdout"}, {"suite.yaml", "no split 'holdout'", "dev, test"});
}

TEST_F(CliBenchBadInput, AnUnknownController) {
  expect_refused(suite_text(), {}, {"telepathy", "available"}, "ibvs,telepathy");
}

TEST_F(CliBenchBadInput, ResumingAFolderOfAnotherSuite) {
  write_file(dir / "suite.yaml", suite_text());
  ASSERT_EQ(run_cli(dir.path(), bench_args("other", {"--max-episodes", "1"})).exit_code, 0);
  write_file(dir / "suite.yaml", suite_text("", 32));  // another test seed: another suite hash
  const std::string before = read_file(dir / "other/bench_manifest.json");
  const CliResult r = run_cli(dir.path(), bench_args("other", {"--max-episodes", "1", "--resume", "other"}));
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_NE(r.err.find("suite"), std::string::npos) << r.describe();
  EXPECT_NE(r.err.find("holds another bench"), std::string::npos) << r.describe();
  EXPECT_EQ(read_file(dir / "other/bench_manifest.json"), before) << "nothing written";
}

TEST_F(CliBenchBadInput, AReportOverRunFoldersOfTwoSuites) {
  write_file(dir / "suite.yaml", suite_text());
  ASSERT_EQ(run_cli(dir.path(), bench_args("a", {"--max-episodes", "1"})).exit_code, 0);
  write_file(dir / "suite.yaml", suite_text("", 32));
  ASSERT_EQ(run_cli(dir.path(), bench_args("b", {"--max-episodes", "1"})).exit_code, 0);
  fs::remove_all(dir / "a/cells/quick/ibvs");
  fs::copy(dir / "b/cells/quick/ibvs", dir / "a/cells/quick/ibvs", fs::copy_options::recursive);
  const CliResult r = run_cli(dir.path(), {"report", "a"});
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  EXPECT_NE(r.err.find("cells/quick/ibvs"), std::string::npos) << r.describe();
  EXPECT_FALSE(fs::exists(dir / "a/report.html"));
}

/// Benches `controllers` into `out` on the suite `text`, capped at one episode a cell.
void bench_capped(const ScratchDir& dir, const std::string& text, const std::string& out,
                  const std::string& controllers) {
  write_file(dir / "suite.yaml", text);
  const CliResult r = run_cli(dir.path(), bench_args(out, {"--max-episodes", "1"}, controllers));
  ASSERT_EQ(r.exit_code, 0) << r.describe();
}

/// `vsgrasp merge joined A B` exits 2 with every `words` in stderr and writes nothing.
void expect_join_refused(const ScratchDir& dir, const std::vector<std::string>& words) {
  const CliResult r = run_cli(dir.path(), {"merge", "joined", "a", "b"});
  EXPECT_EQ(r.exit_code, 2) << r.describe();
  for (const auto& w : words)
    EXPECT_NE(r.err.find(w), std::string::npos) << "'" << w << "' in " << r.describe();
  EXPECT_FALSE(fs::exists(dir / "joined")) << r.describe();
  EXPECT_FALSE(fs::exists(dir / "joined.partial")) << r.describe();
}

TEST_F(CliBenchBadInput, JoiningBenchesOfTwoSuites) {
  bench_capped(dir, suite_text(), "a", "ibvs");
  bench_capped(dir, suite_text("", 32), "b", "oracle");
  expect_join_refused(dir, {"b is a bench of another suite", "suite:"});
}

TEST_F(CliBenchBadInput, JoiningBenchesThatShareAController) {
  bench_capped(dir, suite_text(), "a", "ibvs");
  bench_capped(dir, suite_text(), "b", "ibvs,oracle");
  expect_join_refused(dir, {"controller 'ibvs'", "in another of the benches"});
}

TEST_F(CliBenchBadInput, JoiningAnUnfinishedBench) {
  bench_capped(dir, suite_text(), "a", "ibvs");
  bench_capped(dir, suite_text(), "b", "oracle");
  fs::remove(dir / "b/bench.json");
  expect_join_refused(dir, {"b has no bench.json", "--resume b"});
}

}  // namespace
}  // namespace vsgrasp::tests
