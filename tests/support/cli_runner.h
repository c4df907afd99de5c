// Helpers for the end-to-end tests: run the real `vsgrasp` binary in a shell (std::system) inside a
// scratch folder, capture its exit code, stdout and stderr, and read back the files it wrote.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace vsgrasp::tests {

/// What one CLI invocation did.
struct CliResult {
  int exit_code = -1;    // the shell's exit status (timeout(1) gives 124/137, a signal 128 + n)
  bool ran = false;      // std::system could start a shell at all
  std::string out, err;  // the child's stdout and stderr
  std::string command;   // the shell command line, for failure messages
  /// The exit code a test can show in a message: code, command and the tail of stderr.
  std::string describe() const;
};

/// A scratch folder under the system temp dir, removed on destruction unless the environment has
/// VSGRASP_KEEP_TEST_DIRS=1 (then its path is printed to stderr, to look at after a failure).
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// Single-quotes `s` for /bin/sh.
std::string shell_quote(const std::string& s);

/// The vsgrasp binary this test was built with (compile definition VSGRASP_CLI).
std::string cli_path();

/// Runs `env_prefix timeout timeout_s vsgrasp args...` with `cwd` as working directory. `env_prefix`
/// is prepended verbatim (e.g. "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json ").
CliResult run_cli(const std::filesystem::path& cwd, const std::vector<std::string>& args,
                  const std::string& env_prefix = "", int timeout_s = 300);

/// `run --controller CONTROLLER --scenario assets/scenarios/paper.yaml --episodes 4 --seed 5 --quiet --out
/// OUT` followed by `extra`: the short run the run-folder tests interrupt, resume and compare.
std::vector<std::string> paper_run_args(const std::string& controller, const std::string& out,
                                        const std::vector<std::string>& extra = {});

/// Whole file as bytes; throws std::runtime_error naming the file if it cannot be read.
std::string read_file(const std::filesystem::path& path);

/// Writes `text` to `path` (replacing it); throws std::runtime_error naming the file if it cannot.
void write_file(const std::filesystem::path& path, const std::string& text);

/// Lines of a text file (without the '\n').
std::vector<std::string> read_lines(const std::filesystem::path& path);

/// Splits one CSV line at commas (the project's CSVs have no quoted fields).
std::vector<std::string> split_csv(const std::string& line);

/// False for the files of a run folder that may differ between runs of one configuration: timing.json
/// (wall-clock times), manifest.json and a bench's bench_manifest.json (host, start time, command line,
/// jobs).
bool reproducible_output(const std::filesystem::path& relative_path);

/// Sorted relative paths of every regular file under `root`.
std::vector<std::string> list_files(const std::filesystem::path& root);

}  // namespace vsgrasp::tests
