// Injected faults, each as a user meets it: the output folder's disk fills during a run (a small tmpfs),
// the folder turns read-only, a worker is killed (SIGKILL) or crashes (SIGSEGV) mid-episode, the run gets
// SIGTERM or SIGINT, one worker cannot create its EGL context, a training's checkpoint weights are cut
// short. Each checks the message (what happened and what to do), what is left (DIR.partial with whole
// result lines, never DIR), and that --resume, or a rerun, ends with the bytes of the uninterrupted run.
// The full disk mounts a tmpfs and needs root; elsewhere it says so and skips.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <nlohmann/json.hpp>

#include "tests/support/background_run.h"

namespace vsgrasp::tests {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> oracle_run(const std::string& out, const std::vector<std::string>& extra = {}) {
  return paper_run_args("oracle", out, extra);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// A tmpfs mounted at `dir` for the test's life (root only): a disk that can fill or turn read-only.
class Tmpfs {
 public:
  Tmpfs(const fs::path& dir, std::uintmax_t bytes) : dir_(dir) {
    fs::create_directories(dir);
    mounted_ = ::geteuid() == 0 && std::system(("mount -t tmpfs -o size=" + std::to_string(bytes) +
                                                " tmpfs " + shell_quote(dir.string()) + " 2>/dev/null")
                                                   .c_str()) == 0;
  }
  ~Tmpfs() {
    if (mounted_) std::system(("umount -l " + shell_quote(dir_.string())).c_str());
  }
  bool mounted() const { return mounted_; }
  bool remount(const std::string& options) const {
    return std::system(("mount -o remount," + options + " " + shell_quote(dir_.string())).c_str()) == 0;
  }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

std::uintmax_t folder_bytes(const fs::path& dir) {
  std::uintmax_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) n += e.file_size();
  return n;
}

class CliFaults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir("faults");
    const CliResult r = run_cli(dir_->path(), oracle_run("reference"));
    ASSERT_EQ(r.exit_code, 0) << r.describe();
  }
  static void TearDownTestSuite() { delete dir_; }
  static fs::path reference() { return dir_->path() / "reference"; }

  /// What an interrupted run leaves: DIR.partial, no DIR, and results lines that are the reference's first.
  static void expect_kept_prefix(const fs::path& out) {
    EXPECT_FALSE(fs::exists(out)) << "an unfinished run took the final name " << out;
    ASSERT_TRUE(fs::exists(out.string() + ".partial")) << "nothing kept of the interrupted run";
    const auto want = read_lines(reference() / "results.jsonl");
    const fs::path results = out.string() + ".partial/results.jsonl";
    const auto got = fs::exists(results) ? read_lines(results) : std::vector<std::string>{};
    for (std::size_t i = 0; i + 1 < got.size(); ++i) EXPECT_EQ(got[i], want.at(i)) << "results line " << i;
  }
  /// `--resume out` finishes the run with the bytes of the uninterrupted one.
  static void expect_resume_gives_reference(const fs::path& cwd, const std::string& out,
                                            const std::string& what) {
    const CliResult r = run_cli(cwd, oracle_run(out, {"--resume", out}));
    ASSERT_EQ(r.exit_code, 0) << r.describe();
    expect_same_run(reference(), cwd / out, what + ", then --resume, vs the uninterrupted run");
  }
  static ScratchDir* dir_;
};
ScratchDir* CliFaults::dir_ = nullptr;

TEST_F(CliFaults, TheDiskFillsDuringARun) {
  ScratchDir dir("disk_full");
  Tmpfs disk(dir / "disk", folder_bytes(reference()) / 2);  // room for about two of the four episodes
  if (!disk.mounted()) GTEST_SKIP() << "mounting a tmpfs needs root";
  const CliResult r = run_cli(dir.path(), oracle_run("disk/r"));
  EXPECT_EQ(r.exit_code, 1) << r.describe();
  EXPECT_TRUE(contains(r.err, "No space left on device") && contains(r.err, "the disk is full"))
      << "the message does not say the disk is full:\n"
      << r.err;
  EXPECT_TRUE(contains(r.err, "kept in disk/r.partial") && contains(r.err, "--resume disk/r")) << r.err;
  expect_kept_prefix(dir / "disk" / "r");
  ASSERT_TRUE(disk.remount("size=64m"));
  expect_resume_gives_reference(dir.path(), "disk/r", "a full disk");
}

TEST_F(CliFaults, TheOutputFolderTurnsReadOnlyDuringARun) {
  ScratchDir dir("read_only");
  // a tmpfs cannot turn read-only under open files, and root writes into any folder: the run is nobody's
  // (under root), in a folder open to all, whose DIR.partial loses its write permission mid-run
  std::vector<std::string> as_nobody;
  if (::geteuid() == 0) {
    as_nobody = {"setpriv", "--reuid=65534", "--regid=65534", "--clear-groups", "--"};
    fs::permissions(dir.path(), fs::perms::all);
  }
  BackgroundRun run(dir.path(), oracle_run("r"), {}, as_nobody);
  ASSERT_TRUE(run.wait_for_lines(dir / "r.partial" / "results.jsonl", 1)) << run.wait().describe();
  const auto write = fs::perms::owner_write | fs::perms::group_write | fs::perms::others_write;
  fs::permissions(dir / "r.partial", write, fs::perm_options::remove);
  const CliResult r = run.wait();
  fs::permissions(dir / "r.partial", write, fs::perm_options::add);
  EXPECT_EQ(r.exit_code, 1) << r.describe();
  EXPECT_TRUE(contains(r.err, "Permission denied") && contains(r.err, "--resume r")) << r.err;
  expect_kept_prefix(dir / "r");
  expect_resume_gives_reference(dir.path(), "r", "a folder turned read-only");
}

class CliWorkerFaults : public CliFaults, public ::testing::WithParamInterface<int> {};

TEST_P(CliWorkerFaults, AWorkerDyingMidEpisodeStopsTheRunAndResumeFinishesIt) {
  const int sig = GetParam();
  ScratchDir dir("worker_dies");
  BackgroundRun run(dir.path(), oracle_run("r", {"--jobs", "2"}));
  ASSERT_TRUE(run.wait_for_lines(dir / "r.partial" / "results.jsonl", 1)) << run.wait().describe();
  const auto workers = run.children();
  ASSERT_FALSE(workers.empty()) << "no worker process found";
  ::kill(workers.front(), sig);
  const CliResult r = run.wait();
  EXPECT_EQ(r.exit_code, 1) << r.describe();
  const std::string name = sig == SIGKILL ? "SIGKILL" : "SIGSEGV";
  EXPECT_TRUE(contains(r.err, "worker process " + std::to_string(workers.front()) + " was killed by signal " +
                                  std::to_string(sig) + " (" + name))
      << r.err;
  EXPECT_TRUE(contains(r.err, "kept in r.partial") && contains(r.err, "--resume r")) << r.err;
  expect_kept_prefix(dir / "r");
  expect_resume_gives_reference(dir.path(), "r", "a worker killed with " + name);
}
INSTANTIATE_TEST_SUITE_P(Signals, CliWorkerFaults, ::testing::Values(SIGKILL, SIGSEGV),
                         [](const auto& info) { return info.param == SIGKILL ? "Sigkill" : "Sigsegv"; });

class CliSignalFaults : public CliFaults, public ::testing::WithParamInterface<int> {};

TEST_P(CliSignalFaults, TheRunSaysWhatIsKeptAndDiesOfTheSignal) {
  const int sig = GetParam();
  ScratchDir dir("signalled");
  BackgroundRun run(dir.path(), oracle_run("r", {"--jobs", sig == SIGINT ? "1" : "2"}));
  ASSERT_TRUE(run.wait_for_lines(dir / "r.partial" / "results.jsonl", 1)) << run.wait().describe();
  ::kill(run.pid(), sig);
  const CliResult r = run.wait();
  EXPECT_EQ(r.exit_code, 128 + sig) << r.describe();
  const std::string name = sig == SIGINT ? "SIGINT" : "SIGTERM";
  EXPECT_TRUE(contains(r.err, "vsgrasp: interrupted by " + name + "; ") &&
              contains(r.err, "kept in r.partial") && contains(r.err, "--resume r"))
      << r.err;
  expect_kept_prefix(dir / "r");
  expect_resume_gives_reference(dir.path(), "r", name);
}
INSTANTIATE_TEST_SUITE_P(Signals, CliSignalFaults, ::testing::Values(SIGTERM, SIGINT),
                         [](const auto& info) { return info.param == SIGINT ? "Sigint" : "Sigterm"; });

TEST_F(CliFaults, OneWorkerWithoutEglLeavesTheRunToTheOthers) {
  ScratchDir dir("egl_one_worker");
  const std::vector<std::string> fault = {"LD_PRELOAD=" + std::string(VSGRASP_EGL_FAULT_LIBRARY),
                                          "VSGRASP_TEST_EGL_FAILURE_TOKEN=" + (dir / "egl_token").string()};
  BackgroundRun two(dir.path(), oracle_run("r", {"--jobs", "2"}), fault);
  const CliResult r = two.wait();
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  ASSERT_TRUE(fs::exists(dir / "egl_token")) << "the fault was not injected";
  EXPECT_TRUE(contains(r.err, "could not start") && contains(r.err, "eglInitialize") &&
              contains(r.err, "the run goes on with the workers that started"))
      << r.err;
  expect_same_run(reference(), dir / "r", "one of two workers without EGL");
  EXPECT_EQ(nlohmann::json::parse(read_file(dir / "r" / "timing.json"))["jobs"], 1);

  // the only worker: the run stops before it writes anything, and a rerun is the run
  fs::remove(dir / "egl_token");
  BackgroundRun one(dir.path(), oracle_run("s", {"--jobs", "1"}), fault);
  const CliResult alone = one.wait();
  EXPECT_EQ(alone.exit_code, 1) << alone.describe();
  EXPECT_TRUE(contains(alone.err, "eglInitialize")) << alone.err;
  EXPECT_FALSE(fs::exists(dir / "s") || fs::exists(dir / "s.partial")) << "a run without EGL left files";
  const CliResult rerun = run_cli(dir.path(), oracle_run("s"));
  ASSERT_EQ(rerun.exit_code, 0) << rerun.describe();
  expect_same_run(reference(), dir / "s", "a rerun after EGL failed");
}

TEST_F(CliFaults, ATrainingWhoseCheckpointWeightsAreCutShortIsRefusedAndARerunIsTheTraining) {
  ScratchDir dir("weights_cut");
  const fs::path scenario = dir / "short.yaml";
  write_file(scenario, "name: short\nepisode_timeout_s: 6\nmotion: {speed_mps: 0.01}\n");
  const auto train = [&](const std::string& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> a = {"train",      "--scenario", scenario.string(), "--rule", "srv",
                                  "--episodes", "3",          "--seed",          "3",      "--out",
                                  out};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const CliResult whole = run_cli(dir.path(), train("a"));
  ASSERT_EQ(whole.exit_code, 0) << whole.describe();

  // while it runs: the checkpoint's weights are cut to half, then the training is killed
  BackgroundRun run(dir.path(), train("b"));
  ASSERT_TRUE(run.wait_for_lines(dir / "b.partial" / "results.jsonl", 1)) << run.wait().describe();
  // the results line is appended before the checkpoint that counts it: stopped, the state may still be
  // the one before the first episode (no weights file yet); let it run on until a checkpoint has weights
  nlohmann::json state;
  for (int tries = 0; tries < 600; ++tries) {
    ::kill(run.pid(), SIGSTOP);  // between two checkpoints: the state and its weights stay as they are
    state = nlohmann::json::parse(read_file(dir / "b.partial" / "train_state.json"));
    if (!state["weights_file"].get<std::string>().empty()) break;
    ::kill(run.pid(), SIGCONT);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_FALSE(state["weights_file"].get<std::string>().empty()) << state.dump();
  const fs::path weights = dir / "b.partial" / state["weights_file"].get<std::string>();
  ASSERT_TRUE(fs::exists(weights)) << weights;
  fs::resize_file(weights, fs::file_size(weights) / 2);
  ::kill(-run.pid(), SIGKILL);
  run.wait();

  const CliResult resumed = run_cli(dir.path(), train("b", {"--resume"}));
  EXPECT_EQ(resumed.exit_code, 2) << resumed.describe();
  EXPECT_TRUE(contains(resumed.err, state["weights_file"].get<std::string>()) &&
              contains(resumed.err, "damaged") && contains(resumed.err, "--overwrite"))
      << resumed.err;
  const CliResult rerun = run_cli(dir.path(), train("b", {"--overwrite"}));
  ASSERT_EQ(rerun.exit_code, 0) << rerun.describe();
  for (const char* f : {"weights.ckpt", "learning_curve.csv", "results.jsonl"})
    EXPECT_EQ(read_file(dir / "a" / f), read_file(dir / "b" / f)) << f;
}

}  // namespace
}  // namespace vsgrasp::tests
