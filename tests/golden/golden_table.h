// Reduced-rate trajectory goldens: a trajectory.csv cut to every k-th row and a set of columns, written
// with a provenance header, and compared column by column with per-column tolerances. A comparison names
// the first diverging column, row and time.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace vsgrasp::tests {

/// Columns a golden keeps and how exactly each must match (0 = text equality).
struct GoldenColumn {
  std::string name;
  double tolerance = 0.0;
};

/// The columns of every golden: physics, joint commands, phase, perception and control figures.
const std::vector<GoldenColumn>& golden_columns();

struct GoldenTable {
  std::map<std::string, std::string> provenance;  // "# key: value" header lines
  std::vector<std::string> header;                // "row" + column names
  std::vector<std::vector<std::string>> rows;
};

/// trajectory.csv reduced to every `every`-th data row and golden_columns() (plus the data-row index).
GoldenTable reduce_trajectory(const std::filesystem::path& trajectory, int every);
void write_golden(const std::filesystem::path& path, const GoldenTable& table);
GoldenTable read_golden(const std::filesystem::path& path);

struct GoldenDiff {
  int diverged_values = 0;
  std::string first;  // "column X, trajectory row R (time_s T): golden G, now N (tolerance E)"; "" if none
  bool length_differs = false;
};
/// Compares `now` against `golden` (same header required; throws std::runtime_error otherwise).
GoldenDiff compare_golden(const GoldenTable& golden, const GoldenTable& now);

/// The GL renderer a `vsgrasp` run reported on stderr ("[render] ... GL_RENDERER=X, GL_VERSION=Y").
std::string gl_renderer_from_log(const std::string& stderr_text);
std::string gl_version_from_log(const std::string& stderr_text);

}  // namespace vsgrasp::tests
