#include "runs/cli/python_script.h"

#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "common/assets_dir.h"
#include "common/child_spawn.h"

extern char** environ;

namespace vsgrasp::runs {
namespace {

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

/// Runs `python script args...`; its exit status, 128 + n when killed by signal n.
int spawn_and_wait(const std::string& python, const std::string& script, const std::vector<std::string>& rest,
                   const std::string& install_hint) {
  const ChildSpawnAttributes attr;
  std::vector<std::string> args{python, script};
  args.insert(args.end(), rest.begin(), rest.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, python.c_str(), nullptr, attr.get(), argv.data(), environ);
  if (rc != 0) {
    throw std::runtime_error("cannot start " + python + ": " + std::strerror(rc) + "; " + install_hint);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  }
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status);
}

}  // namespace

int run_python_script(const std::string& script, const std::vector<std::string>& args,
                      const std::string& install_hint) {
  const std::string path = assets_dir() + "/" + script;
  if (::access(path.c_str(), R_OK) != 0)
    throw std::runtime_error(path + ": missing (the assets folder is incomplete; reinstall vsgrasp)");
  const std::string python = python_program();
  if (python.empty()) throw std::runtime_error("python3 is not installed: " + install_hint);
  return spawn_and_wait(python, path, args, install_hint);
}

}  // namespace vsgrasp::runs
