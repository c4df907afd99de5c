// Runs the way researchers run them: `--jobs 2` writes the bytes of `--jobs 1`; shards 0/2 and
// 1/2 merged equal the unsharded run; a run killed with SIGKILL at a random point and resumed equals the
// uninterrupted run. ibvs (image-driven) on paper.yaml, 4 episodes; only timing.json and manifest.json
// may differ (wall-clock times, host, command line).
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

std::vector<std::string> ibvs_run(const std::string& out, const std::vector<std::string>& extra = {}) {
  return paper_run_args("ibvs", out, extra);
}

class CliParallelRuns : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir("parallel");
    const CliResult r = run_cli(dir_->path(), ibvs_run("reference"));
    ASSERT_EQ(r.exit_code, 0) << r.describe();
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path reference() { return dir_->path() / "reference"; }
  static ScratchDir* dir_;
};
ScratchDir* CliParallelRuns::dir_ = nullptr;

TEST_F(CliParallelRuns, TwoJobsWriteTheBytesOfOneJob) {
  ScratchDir dir("jobs2");
  const CliResult r = run_cli(dir.path(), ibvs_run("two", {"--jobs", "2"}));
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  expect_same_run(reference(), dir / "two", "--jobs 2 vs --jobs 1");
  const auto timing = nlohmann::json::parse(read_file(dir / "two" / "timing.json"));
  EXPECT_EQ(timing["jobs"], 2);
}

TEST_F(CliParallelRuns, ShardsMergedEqualTheUnshardedRun) {
  ScratchDir dir("shards");
  const CliResult s0 = run_cli(dir.path(), ibvs_run("s0", {"--shard", "0/2"}));
  // the second shard from a Slurm array task's environment (task ids 4-5: SLURM_ARRAY_TASK_MIN=4)
  const CliResult s1 = run_cli(dir.path(), ibvs_run("s1"),
                               "SLURM_ARRAY_TASK_ID=5 SLURM_ARRAY_TASK_COUNT=2 SLURM_ARRAY_TASK_MIN=4 ");
  ASSERT_EQ(s0.exit_code, 0) << s0.describe();
  ASSERT_EQ(s1.exit_code, 0) << s1.describe();
  EXPECT_EQ(read_lines(dir / "s0" / "results.jsonl").size(), 2u);
  EXPECT_TRUE(fs::exists(dir / "s1" / "episode_0003")) << "shard 1/2 runs episodes 1 and 3";
  const CliResult m = run_cli(dir.path(), {"merge", "merged", "s1", "s0"});
  ASSERT_EQ(m.exit_code, 0) << m.describe();
  expect_same_run(reference(), dir / "merged", "shards 0/2 + 1/2 merged vs the unsharded run");
}

TEST_F(CliParallelRuns, KilledAtARandomPointAndResumedEqualsTheUninterruptedRun) {
  ScratchDir dir("resume");
  std::random_device device;
  const int delay_ms = 300 + static_cast<int>(device() % 1700);  // the run takes ~2-4 s with 2 jobs
  std::string trace = "killed after ";  // += : GCC 12's -Wrestrict is wrong about "literal" + std::string
  trace += std::to_string(delay_ms) + " ms";
  SCOPED_TRACE(trace);
  std::string cmd = "cd ";
  cmd += shell_quote(dir.path().string()) + " && exec setsid " + shell_quote(cli_path());
  for (const auto& a : ibvs_run("r", {"--jobs", "2"})) {
    cmd += ' ';
    cmd += shell_quote(a);
  }
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", (cmd + " 2>/dev/null").c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  ::kill(-pid, SIGKILL);  // setsid: the run leads its own process group, with its workers
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  const bool was_killed = fs::exists(dir / "r.partial");
  const CliResult resumed = run_cli(dir.path(), ibvs_run("r", {"--resume", "r"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.describe();
  EXPECT_FALSE(fs::exists(dir / "r.partial"));
  expect_same_run(reference(), dir / "r", "killed + --resume vs the uninterrupted run");
  if (was_killed) {
    const auto manifest = nlohmann::json::parse(read_file(dir / "r" / "manifest.json"));
    EXPECT_EQ(manifest["resumes"].size(), 1u) << "the resumed start is recorded in manifest.json";
  }
  const CliResult again = run_cli(dir.path(), ibvs_run("r", {"--resume", "r"}));
  EXPECT_EQ(again.exit_code, 0) << again.describe();
  EXPECT_NE(again.err.find("nothing to do"), std::string::npos) << again.describe();
}

// A sweep point is the run `vsgrasp run --set KEY=VALUE` would write; sweep.csv has one row per point.
TEST(CliSweep, EachPointIsTheRunOfItsSetAndTheCsvHasEveryPoint) {
  ScratchDir dir("sweep");
  const std::vector<std::string> common = {"--episodes", "1", "--seed", "4", "--quiet"};
  std::vector<std::string> sweep = {
      "sweep", "--controllers", "oracle", "--set", "motion.speed_mps=0.01,0.03", "--out", "sw"};
  sweep.insert(sweep.end(), common.begin(), common.end());
  const CliResult r = run_cli(dir.path(), sweep);
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  std::vector<std::string> single = {"run",   "--controller", "oracle", "--set", "motion.speed_mps=0.03",
                                     "--out", "one"};
  single.insert(single.end(), common.begin(), common.end());
  const CliResult one = run_cli(dir.path(), single);
  ASSERT_EQ(one.exit_code, 0) << one.describe();
  EXPECT_TRUE(read_file(dir / "sw/oracle/motion.speed_mps=0.03/summary.json") ==
              read_file(dir / "one/summary.json"));
  const auto rows = read_lines(dir / "sw" / "sweep.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(split_csv(rows[0]).at(6), "wilson95_low");
  EXPECT_EQ(split_csv(rows[2]).at(2), "0.03");
  EXPECT_TRUE(fs::exists(dir / "sw" / "sweep.png"));
  sweep.push_back("--resume");  // every point complete: nothing runs, the outputs are written again
  const CliResult again = run_cli(dir.path(), sweep);
  ASSERT_EQ(again.exit_code, 0) << again.describe();
  EXPECT_EQ(read_lines(dir / "sw" / "sweep.csv"), rows);
}

}  // namespace
}  // namespace vsgrasp::tests
