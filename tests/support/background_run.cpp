#include "tests/support/background_run.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

namespace vsgrasp::tests {
namespace fs = std::filesystem;

BackgroundRun::BackgroundRun(const fs::path& cwd, const std::vector<std::string>& args,
                             const std::vector<std::string>& env, const std::vector<std::string>& prefix)
    : stderr_file_(cwd / ("stderr_of_background_run_" + std::to_string(::getpid()) + ".txt")) {
  std::vector<std::string> argv_text = prefix;
  argv_text.push_back(cli_path());
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  pid_ = ::fork();
  if (pid_ != 0) return;
  ::setpgid(0, 0);
  if (::chdir(cwd.c_str()) != 0) ::_exit(126);
  const int err = ::open(stderr_file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int null = ::open("/dev/null", O_WRONLY);
  if (err < 0 || null < 0) ::_exit(126);
  ::dup2(err, STDERR_FILENO);
  ::dup2(null, STDOUT_FILENO);
  for (const auto& e : env) ::putenv(const_cast<char*>(e.c_str()));
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execvp(argv_text.front().c_str(), argv.data());
  ::_exit(127);
}

BackgroundRun::~BackgroundRun() {
  if (pid_ > 0 && !reaped_) {
    ::kill(-pid_, SIGKILL);
    ::waitpid(pid_, &status_, 0);
  }
  std::error_code ignored;
  fs::remove(stderr_file_, ignored);
}

bool BackgroundRun::running() {
  if (reaped_) return false;
  if (::waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
  return !reaped_;
}

bool BackgroundRun::wait_for_lines(const fs::path& file, std::size_t lines, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    std::ifstream in(file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    if (static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) >= lines) return true;
    if (!running()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

std::vector<pid_t> BackgroundRun::children() const {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string text;
    std::getline(stat, text);
    const auto close = text.rfind(')');  // "pid (comm) state ppid ..."
    if (close == std::string::npos) continue;
    std::istringstream rest(text.substr(close + 1));
    std::string state;
    pid_t ppid = -1;
    rest >> state >> ppid;
    if (ppid == pid_) out.push_back(std::stoi(name));
  }
  return out;
}

CliResult BackgroundRun::wait() {
  if (!reaped_) ::waitpid(pid_, &status_, 0);
  reaped_ = true;
  CliResult r;
  r.ran = true;
  r.exit_code = WIFSIGNALED(status_) ? 128 + WTERMSIG(status_) : WEXITSTATUS(status_);
  r.command = "vsgrasp (in the background)";
  std::ifstream in(stderr_file_, std::ios::binary);
  r.err.assign((std::istreambuf_iterator<char>(in)), {});
  return r;
}

void expect_same_run(const fs::path& expected, const fs::path& actual, const std::string& what) {
  const auto files = list_files(expected);
  EXPECT_EQ(files, list_files(actual)) << what << ": other files than the reference run";
  int compared = 0;
  for (const auto& f : files) {
    if (!reproducible_output(f)) continue;
    EXPECT_TRUE(fs::exists(actual / f) && read_file(expected / f) == read_file(actual / f))
        << f << " differs: " << what;
    ++compared;
  }
  EXPECT_GE(compared, 10) << "too few files compared";
}

}  // namespace vsgrasp::tests
