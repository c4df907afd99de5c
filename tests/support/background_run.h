// The real vsgrasp binary started in the background, for the tests that interrupt a run: signals to it,
// its worker processes killed, its output folder filling up or turning read-only under it.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {

class BackgroundRun {
 public:
  /// Starts `prefix... vsgrasp args...` in `cwd`, in a process group of its own, with `env` ("NAME=value")
  /// added to the environment; stdout is dropped, stderr kept for wait(). `prefix` is a program and its
  /// arguments that runs the rest (e.g. setpriv to run as another user); empty: vsgrasp itself.
  BackgroundRun(const std::filesystem::path& cwd, const std::vector<std::string>& args,
                const std::vector<std::string>& env = {}, const std::vector<std::string>& prefix = {});
  ~BackgroundRun();  // kills the process group if it is still running
  BackgroundRun(const BackgroundRun&) = delete;
  BackgroundRun& operator=(const BackgroundRun&) = delete;

  pid_t pid() const { return pid_; }
  /// Polls until `file` holds at least `lines` newline-terminated lines; false when the run ended first or
  /// after `timeout_s`.
  bool wait_for_lines(const std::filesystem::path& file, std::size_t lines, double timeout_s = 120);
  /// The run's child processes (its episode workers), from /proc.
  std::vector<pid_t> children() const;
  /// Waits for the end: the exit code as a shell reports it (128 + n for signal n) and stderr.
  CliResult wait();

 private:
  bool running();
  pid_t pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
  std::filesystem::path stderr_file_;
};

/// Every reproducible file of the run folder `expected` (reproducible_output) exists in `actual` with the
/// same bytes, and `actual` has no other files; `what` names the comparison in failure messages.
void expect_same_run(const std::filesystem::path& expected, const std::filesystem::path& actual,
                     const std::string& what);

}  // namespace vsgrasp::tests
