// Trajectory regression: the oracle's trajectory.csv for episode 0 of seed 1 (default scenario), every
// 10th row of a subset of columns, against the golden copy in tests/golden/. Numbers must agree within
// 1e-6 (physics is bit-deterministic on one build; the tolerance covers compiler/libm differences), phase
// names exactly. When a change of behaviour is intended, regenerate the golden file:
//   VSGRASP_REGENERATE_GOLDEN=1 ctest --test-dir build -R '^Golden\.'
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "tests/support/cli_runner.h"

namespace vsgrasp::tests {
namespace {
namespace fs = std::filesystem;

constexpr double kTolerance = 1e-6;
constexpr int kEvery = 10;
const std::vector<std::string> kColumns = {"time_s",   "phase",   "q1_rad",    "q2_rad",   "q3_rad",
                                           "q4_rad",   "q5_rad",  "opening_m", "cube_x_m", "cube_y_m",
                                           "cube_z_m", "tcp_x_m", "tcp_y_m",   "tcp_z_m"};
const std::string kRegenerate = "VSGRASP_REGENERATE_GOLDEN=1 ctest --test-dir <build> -R '^Golden\\.'";

/// Rows of trajectory.csv reduced to "row" (the data row index) + kColumns, every kEvery-th row.
std::vector<std::vector<std::string>> sample(const fs::path& trajectory) {
  const auto lines = read_lines(trajectory);
  if (lines.empty()) throw std::runtime_error(trajectory.string() + " is empty");
  const auto header = split_csv(lines[0]);
  std::vector<size_t> index;
  for (const auto& c : kColumns) {
    const auto it = std::find(header.begin(), header.end(), c);
    if (it == header.end()) throw std::runtime_error(trajectory.string() + " has no column " + c);
    index.push_back(static_cast<size_t>(it - header.begin()));
  }
  std::vector<std::vector<std::string>> rows;
  for (size_t r = 1; r < lines.size(); r += kEvery) {
    const auto f = split_csv(lines[r]);
    if (f.size() != header.size())
      throw std::runtime_error(trajectory.string() + ": short row " + std::to_string(r));
    std::vector<std::string> row = {std::to_string(r - 1)};
    for (size_t i : index) row.push_back(f[i]);
    rows.push_back(row);
  }
  return rows;
}

std::string join(const std::vector<std::string>& f) {
  std::string s;
  for (const auto& x : f) s += (s.empty() ? "" : ",") + x;
  return s;
}

TEST(Golden, OracleTrajectoryOfSeed1Episode0MatchesGoldenCopy) {
  ScratchDir dir("golden");
  const CliResult r = run_cli(
      dir.path(), {"run", "--controller", "oracle", "--episodes", "1", "--seed", "1", "--out", "out"});
  ASSERT_EQ(r.exit_code, 0) << r.describe();
  const auto rows = sample(dir / "out" / "episode_0000" / "trajectory.csv");
  std::vector<std::string> header = {"row"};
  header.insert(header.end(), kColumns.begin(), kColumns.end());

  const fs::path golden = VSGRASP_GOLDEN_FILE;
  const char* regen = std::getenv("VSGRASP_REGENERATE_GOLDEN");
  if (regen && std::string(regen) == "1") {
    std::ofstream out(golden, std::ios::binary | std::ios::trunc);
    out << join(header) << "\n";
    for (const auto& row : rows) out << join(row) << "\n";
    ASSERT_TRUE(out.good()) << "cannot write " << golden;
    GTEST_SKIP() << "regenerated " << golden << " (" << rows.size() << " rows); review and commit it";
  }

  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; create it with: " << kRegenerate;
  const auto lines = read_lines(golden);
  ASSERT_FALSE(lines.empty()) << golden << " is empty";
  ASSERT_EQ(lines[0], join(header)) << golden
                                    << " has other columns than this test; regenerate: " << kRegenerate;
  const size_t n_golden = lines.size() - 1;
  EXPECT_EQ(rows.size(), n_golden) << "the episode now logs " << rows.size() << " sampled rows (every "
                                   << kEvery << "th), the golden copy " << n_golden
                                   << ": the episode ends at another time."
                                   << " If intended, regenerate: " << kRegenerate;
  int reported = 0, diverged = 0;
  for (size_t i = 0; i < std::min(rows.size(), n_golden); ++i) {
    const auto expected = split_csv(lines[i + 1]);
    ASSERT_EQ(expected.size(), header.size()) << golden << " line " << i + 2 << " is malformed";
    for (size_t c = 0; c < header.size(); ++c) {
      const std::string& want = expected[c];
      const std::string& got = rows[i][c];
      bool same;
      if (header[c] == "phase" || header[c] == "row") {
        same = want == got;
      } else {
        const double a = std::stod(want), b = std::stod(got);
        same = (std::isnan(a) && std::isnan(b)) || std::abs(a - b) <= kTolerance;
      }
      if (same) continue;
      ++diverged;
      if (reported++ < 10) {
        ADD_FAILURE() << "trajectory diverged from the golden copy: column " << header[c]
                      << ", trajectory.csv data row " << rows[i][0] << " (time_s " << rows[i][1]
                      << "): golden " << want << ", now " << got
                      << (header[c] == "phase" ? "" : " (tolerance 1e-6)")
                      << ".\nIf the change is intended, regenerate the golden file: " << kRegenerate;
      }
    }
  }
  EXPECT_EQ(diverged, 0) << diverged << " values diverged in total (first 10 reported above); golden file "
                         << golden;
}

}  // namespace
}  // namespace vsgrasp::tests
