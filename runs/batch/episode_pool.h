// Where a run's episodes execute: one EpisodeWorker per process (it owns that process's EGL context), and
// a pool of J of them. With J > 1 the workers are forked processes fed episode indices over pipes as they
// become free; each reports its episode's results.jsonl line and timing back. Results depend only on
// (seed, episode index), never on which worker ran an episode, so any J gives the same bytes.
#pragma once

#include <sys/types.h>

#include <any>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runs/batch/fork_hooks.h"
#include "runs/episode/episode_runner.h"

namespace vsgrasp::runs {

/// What every episode of a run shares; fixed before any worker starts.
struct EpisodeJob {
  const Scenario* scenario = nullptr;
  const RunOptions* options = nullptr;
  std::uint64_t base_seed = 1;
  std::string urdf_path;                                  // empty: assets/rvm2/rvm2.urdf
  const std::any* controller_batch = nullptr;             // the controller kind's prepare_batch()
  std::function<std::filesystem::path(int)> episode_dir;  // creates and returns episode_NNNN/
};

/// One finished episode: its results.jsonl line (exact bytes, no newline) and its wall-time parts.
struct EpisodeReport {
  int episode = 0;
  std::string line;
  nlohmann::ordered_json timing;
};

/// Runs episodes in this process and writes their files (trajectory.csv, plot.png, frames, timing.json,
/// each fsync'ed before the report returns).
class EpisodeWorker {
 public:
  /// Creates the renderer; throws render::EglError when no EGL context can be made.
  explicit EpisodeWorker(const EpisodeJob& job);
  ~EpisodeWorker();
  nlohmann::ordered_json gl_info() const;
  EpisodeReport run(int episode);

 private:
  EpisodeJob job_;
  std::unique_ptr<render::Renderer> renderer_;
  EpisodeResources resources_;
};

/// A renderer that keeps its device report to itself (a run prints it once: gl_info()["summary"]).
std::unique_ptr<render::Renderer> quiet_renderer();

/// The number of cores this process may run on (its CPU affinity, e.g. a Slurm allocation).
int usable_cores();

class EpisodePool {
 public:
  /// jobs == 1: an EpisodeWorker in this process. jobs > 1: forks `jobs` worker processes (this process
  /// must not have started threads or an EGL context), each with LP_NUM_THREADS = max(1, cores / jobs)
  /// unless the environment sets it. A worker that cannot start is left out with a message on stderr;
  /// throws what a worker's start threw (EGL errors, ...) when none starts, or bad input (ScenarioError).
  EpisodePool(const EpisodeJob& job, int jobs);
  ~EpisodePool();  // stops the workers (kills them if a run was cut short)
  EpisodePool(const EpisodePool&) = delete;
  EpisodePool& operator=(const EpisodePool&) = delete;

  /// GL_VENDOR, GL_RENDERER, ... of the workers' contexts (they must all agree; an error otherwise).
  const nlohmann::ordered_json& gl_info() const { return gl_info_; }
  /// The workers running episodes: `jobs`, less those that could not start (each one's error is printed).
  int jobs() const { return jobs_; }

  /// Runs `episodes`; calls `on_done` in this process as each finishes (in completion order). A worker
  /// that fails or dies stops the run with std::runtime_error naming it and the episode.
  void run(const std::vector<int>& episodes, const std::function<void(const EpisodeReport&)>& on_done);

 private:
  struct Child {
    pid_t pid = -1;
    int to_child = -1, from_child = -1;
    std::string buffer;  // bytes read, not yet a whole line
    int busy_with = -1;  // the episode it is running, -1: idle
  };
  void start_children(const EpisodeJob& job, int jobs);
  void fork_worker(const EpisodeJob& job, pid_t parent);  // one worker process and its two pipes
  void keep_started_workers();  // waits for each worker's hello; drops those that could not start
  nlohmann::ordered_json receive(Child& child);  // the next message; throws on EOF
  void stop(bool kill_them);
  static void close_child(Child& child);  // closes its pipes and waits for it

  std::unique_ptr<EpisodeWorker> local_;
  std::vector<Child> children_;
  nlohmann::ordered_json gl_info_;
  int jobs_ = 1;
};

}  // namespace vsgrasp::runs
