#include "runs/cli/report_command.h"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/assets_dir.h"
#include "common/child_spawn.h"

extern char** environ;

namespace vsgrasp::runs {
namespace {

constexpr const char* kPythonHint =
    "install the Debian packages python3 and python3-jinja2 (apt-get install python3 python3-jinja2)";

bool is_program(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

/// The interpreter: $VSGRASP_REPORT_PYTHON when set, else Debian's /usr/bin/python3 (where python3-jinja2 is
/// installed, even when another python3 comes first in PATH), else python3 in PATH; "" when none.
std::string python_program() {
  if (const char* env = std::getenv("VSGRASP_REPORT_PYTHON"); env && *env) return env;
  if (is_program("/usr/bin/python3")) return "/usr/bin/python3";
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  for (std::size_t start = 0; start <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string candidate = dirs.substr(start, end - start) + "/python3";
    if (end > start && is_program(candidate)) return candidate;
    start = end + 1;
  }
  return {};
}

/// Runs `python make_report.py folder` with our stdin, stdout and stderr (an argv array, no shell; the
/// child gets an empty signal mask and SIGPIPE's default action); its exit status, 128 + n when killed by
/// signal n.
int run_report_script(const std::string& python, const std::string& script, const std::string& folder) {
  const ChildSpawnAttributes attr;
  std::vector<std::string> args{python, script, folder};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, python.c_str(), nullptr, attr.get(), argv.data(), environ);
  if (rc != 0) {
    throw std::runtime_error("cannot start " + python + ": " + std::strerror(rc) + "; " + kPythonHint);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  }
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status);
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto folder = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "write DIR/report.html (and DIR/report_files/) from a bench folder: scores, heat map, profiles, "
      "paired comparisons, failure modes, example episodes; static files that open from disk");
  cmd->add_option("folder", *folder, "the bench folder (vsgrasp bench --out DIR)")->required();
  cmd->callback([folder] {
    const std::string script = assets_dir() + "/report/make_report.py";
    if (::access(script.c_str(), R_OK) != 0) {
      throw std::runtime_error(script + ": missing (the assets folder is incomplete; reinstall vsgrasp)");
    }
    const std::string python = python_program();
    if (python.empty()) throw std::runtime_error("python3 is not installed: " + std::string(kPythonHint));
    const int status = run_report_script(python, script, *folder);
    if (status != 0) throw CLI::RuntimeError(status);  // the script has said why; its status is ours
  });
}

}  // namespace vsgrasp::runs
