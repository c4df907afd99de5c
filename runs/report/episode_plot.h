// plot.png beside an episode's trajectory.csv: image error (eq. 14) and corner detection error over time,
// and the TCP's horizontal distance from the cube and height above it, with the grasp phases shaded.
#pragma once

#include <filesystem>

namespace vsgrasp::runs {

/// Reads `trajectory_csv` (the runner's columns) and writes the two-panel plot to `png`.
/// Throws std::runtime_error if the file cannot be read or lacks a column.
void write_episode_plot(const std::filesystem::path& trajectory_csv, const std::filesystem::path& png);

}  // namespace vsgrasp::runs
