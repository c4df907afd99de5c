// With EGL pointed at a vendor file that does not exist, the renderer must fail with one clear EglError
// (naming EGL and the remedy), exit non-zero, not crash and not hang. Runs render_probe in a child process
// because libglvnd reads __EGL_VENDOR_LIBRARY_FILENAMES once per process.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

extern char** environ;

namespace {

struct ChildResult {
  bool exited = false;  // normal exit (not a signal, not killed by our timeout)
  int code = -1;
  bool timed_out = false;
  std::string output;
};

ChildResult run_with_env(const std::string& exe, const std::vector<std::string>& extra_env,
                         double timeout_s) {
  std::vector<std::string> env_strings(extra_env);
  for (char** e = environ; *e; ++e) {
    const std::string s = *e;
    bool overridden = false;
    for (const auto& x : extra_env) overridden |= s.substr(0, s.find('=')) == x.substr(0, x.find('='));
    if (!overridden) env_strings.push_back(s);
  }
  std::vector<char*> envp;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  int fds[2];
  if (pipe(fds) != 0) return {};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  std::string exe_copy = exe;
  char* argv[] = {exe_copy.data(), nullptr};
  pid_t pid = 0;
  ChildResult result;
  const int rc = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv, envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    result.output = "posix_spawn failed";
    return result;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  char buf[4096];
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      result.timed_out = true;
      kill(pid, SIGKILL);
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
    const ssize_t n = read(fds[0], buf, sizeof(buf));
    if (n <= 0) break;  // EOF: the child closed its output
    result.output.append(buf, n);
  }
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  result.exited = !result.timed_out && WIFEXITED(status);
  result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

TEST(NoEgl, ClearErrorNonZeroExitNoHang) {
  const ChildResult r =
      run_with_env(VSGRASP_RENDER_PROBE, {"__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json"}, 30.0);
  ASSERT_FALSE(r.timed_out) << "render_probe hung without EGL; output so far:\n" << r.output;
  ASSERT_TRUE(r.exited) << "render_probe crashed without EGL:\n" << r.output;
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("EGL"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("apt-get install"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("__EGL_VENDOR_LIBRARY_FILENAMES"), std::string::npos) << r.output;
}

TEST(NoEgl, ProbeSucceedsWithNormalEnvironment) {
  const ChildResult r = run_with_env(VSGRASP_RENDER_PROBE, {}, 60.0);
  ASSERT_FALSE(r.timed_out) << r.output;
  ASSERT_TRUE(r.exited) << r.output;
  if (r.code == 1) GTEST_SKIP() << "EGL cannot start on this machine: " << r.output;
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("GL_RENDERER="), std::string::npos) << r.output;
}

}  // namespace
