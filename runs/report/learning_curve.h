// The learner's record of a training: learning_curve.csv (one row per learning step) and fig6.png, the
// paper's Fig. 6 (image error e of eq. 14 versus learning step, with a moving median so the trend reads).
#pragma once

#include <filesystem>
#include <functional>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/user_input_error.h"
#include "learning/learning_sample.h"

namespace vsgrasp::runs {

using learning::LearningSample;

struct CurveRow {
  int episode = 0;
  LearningSample sample;
};

/// The CSV header line (with newline): step,episode,time_s,e_px,de_px,r,sigma,max_abs_w.
std::string learning_curve_header();
/// The rows as CSV text (shortest round-trip numbers, so equal values give equal bytes).
std::string learning_curve_rows(const std::vector<CurveRow>& rows);
/// A learning_curve.csv that cannot be read back (missing, damaged, edited); what() names the file and line.
class CurveFileError : public std::runtime_error, public UserInputError {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads a curve CSV (learning_curve.csv, held_out.csv): refuses a file that cannot be opened ("cannot open
/// the `what`") or whose first line is not `header` ("not a `kind` header"; CRLF line ends accepted), then
/// hands each data line's numbers to `row` with "FILE:LINE: " for its messages. Every cell must be a finite
/// number, except in column `nan_column` (0-based; -1: none), which may be NaN. Throws CurveFileError.
void read_curve_file(const std::filesystem::path& path, const std::string& header, const std::string& kind,
                     const std::string& what,
                     const std::function<void(const std::vector<double>&, const std::string&)>& row,
                     int nan_column = -1);

/// Reads a learning_curve.csv back (resume, `fig6 --curve`); throws CurveFileError naming the file and line.
std::vector<CurveRow> read_learning_curve(const std::filesystem::path& path);

/// First-10 % / last-10 % figures of a curve (the ratio of the late to the early learning error).
struct CurveFigures {
  long long steps = 0;
  double first_mean_err_px = 0, last_mean_err_px = 0, ratio = 0;
};
CurveFigures curve_figures(const std::vector<CurveRow>& rows);

/// A chart of e per learning step of rows [0, n) (thinned to ~4000 points) and its moving median over
/// `window` steps.
cv::Mat fig6_panel(const std::vector<CurveRow>& rows, std::size_t n, int window, const std::string& title);

/// Draws e per learning step (light) and its moving median over `window` steps (dark) to `png`.
void write_fig6(const std::vector<CurveRow>& rows, const std::filesystem::path& png, const std::string& title,
                int window = 501);

}  // namespace vsgrasp::runs
