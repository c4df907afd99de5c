// The progress of a long run on stderr: done/total, successes so far, episodes per minute and the ETA.
// On a terminal one line is redrawn; otherwise (a log file, a Slurm job) one line per episode.
#pragma once

#include <chrono>
#include <string>

namespace vsgrasp::runs {

class RunProgress {
 public:
  /// `total` episodes of which `done` (with `successes`) were finished before this process started.
  RunProgress(int total, int done, int successes, bool quiet);
  /// One more episode finished: its index, outcome and (for failures) the reason.
  void episode_done(int episode, bool success, const std::string& outcome, const std::string& reason);
  /// Ends the redrawn line (terminal) so later messages start on their own line.
  void finish();

 private:
  int total_, done_, successes_, done_here_ = 0;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace vsgrasp::runs
