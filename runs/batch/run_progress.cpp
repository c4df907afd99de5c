#include "runs/batch/run_progress.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace vsgrasp::runs {
namespace {

std::string duration_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, t / 60 % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  return buf;
}

}  // namespace

RunProgress::RunProgress(int total, int done, int successes, bool quiet)
    : total_(total), done_(done), successes_(successes), quiet_(quiet), tty_(::isatty(2) == 1) {}

void RunProgress::episode_done(int episode, bool success, const std::string& outcome,
                               const std::string& reason) {
  ++done_;
  ++done_here_;
  successes_ += success;
  if (quiet_) return;
  const double minutes =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() / 60;
  const double per_min = minutes > 0 ? done_here_ / minutes : 0;
  std::ostringstream line;
  line << "[" << done_ << "/" << total_ << "] " << successes_ << " grasped";
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.1f", per_min);
  line << " | " << rate << " episodes/min | ETA "
       << duration_text(per_min > 0 ? (total_ - done_) / per_min * 60 : -1) << " | episode " << episode << " "
       << outcome;
  if (!success && !reason.empty()) line << " (" << reason << ")";
  if (tty_) {
    std::string text = line.str();
    if (text.size() > 150) text = text.substr(0, 147) + "...";
    std::cerr << "\r\033[K" << text << std::flush;
  } else {
    std::cerr << line.str() << "\n";
  }
}

void RunProgress::finish() {
  if (tty_ && !quiet_ && done_here_ > 0) std::cerr << "\n";
}

}  // namespace vsgrasp::runs
