// results.jsonl: one complete JSON line per finished episode, in the run's episode order, made durable
// before the run moves on. Order of writes for an episode (docs/runs.md): the episode's own files
// (trajectory.csv, plot.png, frames, timing.json) are written and fsync'ed, then its line is appended
// with one write() and the file fsync'ed. So a line always means a finished episode with all its files,
// and after a kill -9 or a node failure the file holds whole lines and at most one torn last line.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vsgrasp::runs {

class ResultsLog {
 public:
  /// Opens (creating) `path` for appending. Throws std::runtime_error naming it.
  explicit ResultsLog(const std::filesystem::path& path);
  ~ResultsLog();
  ResultsLog(const ResultsLog&) = delete;
  ResultsLog& operator=(const ResultsLog&) = delete;

  /// Appends `line` + '\n' and fsyncs. Throws std::runtime_error naming the file.
  void append(const std::string& line);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
};

/// The lines of an interrupted run's results.jsonl that are whole: each ends with '\n', parses as a JSON
/// object, and its "episode" is the next one of `episode_order`. The file is truncated after the last
/// such line (a torn line is dropped). A missing file gives no lines. Throws ScenarioError when a whole
/// line belongs to another run (an episode not in the expected order).
std::vector<std::string> recover_results(const std::filesystem::path& path,
                                         const std::vector<int>& episode_order);

/// What an interrupted run's folder `staging` keeps on resume: the whole lines of its results.jsonl
/// (recover_results) and their episode folders; the folders of episodes without a line and temporary
/// files are removed, to be redone.
std::vector<std::string> keep_finished_episodes(const std::filesystem::path& staging,
                                                const std::vector<int>& episode_order);

/// fsync of a file or folder (best effort for folders); throws std::runtime_error naming a file it cannot
/// open.
void sync_path(const std::filesystem::path& path);

/// fsync of every regular file under `dir`, then of `dir` itself.
void sync_tree(const std::filesystem::path& dir);

}  // namespace vsgrasp::runs
