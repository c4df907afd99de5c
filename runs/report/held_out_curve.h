// The held-out learning curve of a training: after every k training episodes the net, frozen, runs a fixed
// set of episodes it never trains on (held_out.csv, one row per evaluation), and learning_curve.png shows
// the held-out mean e and grasp rate against learning steps above the per-step on-line curve (Fig. 6).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "runs/report/learning_curve.h"

namespace vsgrasp::runs {

struct HeldOutRow {
  int after_episodes = 0;        // training episodes done when the net was evaluated (0: the initial net)
  long long learning_steps = 0;  // the training's learning steps by then
  int episodes = 0;              // held-out episodes run
  int grasped = 0;
  double mean_e_px = 0;  // eq. (14) pooled over every servoing frame of the held-out episodes (NaN: none)
  long long servo_steps = 0;
};

/// The CSV header line (with newline): after_episodes,learning_steps,episodes,grasped,mean_e_px,servo_steps.
std::string held_out_header();
/// One row as CSV text (shortest round-trip numbers).
std::string held_out_row_text(const HeldOutRow& row);
/// Reads a held_out.csv back; throws CurveFileError naming the file and line.
std::vector<HeldOutRow> read_held_out(const std::filesystem::path& path);

/// learning_curve.png: held-out mean e (top), held-out grasp rate (middle) and the on-line e per learning
/// step with its moving median (bottom), all against learning steps.
void write_learning_curve_png(const std::vector<HeldOutRow>& held_out, const std::vector<CurveRow>& online,
                              const std::filesystem::path& png, const std::string& title);

}  // namespace vsgrasp::runs
