#include "tests/support/cli_runner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace vsgrasp::tests {
namespace fs = std::filesystem;

std::string CliResult::describe() const {
  std::string tail = err.size() > 2000 ? "..." + err.substr(err.size() - 2000) : err;
  return "command: " + command + "\nexit code: " + std::to_string(exit_code) + "\nstderr:\n" + tail;
}

ScratchDir::ScratchDir(const std::string& tag) {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() /
          ("vsgrasp_test_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  const char* keep = std::getenv("VSGRASP_KEEP_TEST_DIRS");
  if (keep && std::string(keep) == "1") {
    std::cerr << "kept test folder " << path_ << "\n";
    return;
  }
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string cli_path() { return VSGRASP_CLI; }

CliResult run_cli(const fs::path& cwd, const std::vector<std::string>& args, const std::string& env_prefix,
                  int timeout_s) {
  static std::atomic<int> counter{0};
  const int n = counter++;
  const fs::path out_file = cwd / (".cli_stdout_" + std::to_string(n));
  const fs::path err_file = cwd / (".cli_stderr_" + std::to_string(n));
  CliResult r;
  // a test run inside a Slurm array job must not shard its runs: clear the variables vsgrasp reads
  std::string cmd = "env -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_COUNT -u SLURM_ARRAY_TASK_MIN " +
                    env_prefix + "timeout " + std::to_string(timeout_s) + " " + shell_quote(cli_path());
  for (const auto& a : args) {
    cmd += ' ';
    cmd += shell_quote(a);
  }
  r.command = cmd;
  const std::string full = "cd " + shell_quote(cwd.string()) + " && " + cmd + " >" +
                           shell_quote(out_file.string()) + " 2>" + shell_quote(err_file.string());
  const int status = std::system(full.c_str());
  r.ran = status != -1;
  if (r.ran && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (r.ran && WIFSIGNALED(status)) r.exit_code = 128 + WTERMSIG(status);
  std::error_code ec;
  if (fs::exists(out_file)) r.out = read_file(out_file);
  if (fs::exists(err_file)) r.err = read_file(err_file);
  fs::remove(out_file, ec);
  fs::remove(err_file, ec);
  return r;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> read_lines(const fs::path& path) {
  std::istringstream in(read_file(path));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  for (char c : line) {
    if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

std::vector<std::string> list_files(const fs::path& root) {
  std::vector<std::string> files;
  if (!fs::exists(root)) return files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file()) files.push_back(fs::relative(e.path(), root).string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out.good()) throw std::runtime_error("cannot write " + path.string());
}

bool reproducible_output(const std::filesystem::path& relative_path) {
  const std::string name = relative_path.filename().string();
  return name != "timing.json" && name != "manifest.json" && name != "bench_manifest.json";
}

std::vector<std::string> paper_run_args(const std::string& controller, const std::string& out,
                                        const std::vector<std::string>& extra) {
  std::vector<std::string> a = {"run",
                                "--controller",
                                controller,
                                "--scenario",
                                std::string(VSGRASP_ASSETS_DIR) + "/scenarios/paper.yaml",
                                "--episodes",
                                "4",
                                "--seed",
                                "5",
                                "--quiet",
                                "--out",
                                out};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

}  // namespace vsgrasp::tests
