#include "runs/report/learning_curve.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <stdexcept>

#include "runs/report/line_chart.h"
#include "runs/report/png_file.h"

namespace vsgrasp::runs {
namespace {

void append_number(std::string& out, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

double mean_err(const std::vector<CurveRow>& rows, std::size_t from, std::size_t to) {
  double s = 0;
  for (std::size_t i = from; i < to; ++i) s += rows[i].sample.err_px;
  return to > from ? s / static_cast<double>(to - from) : 0.0;
}

}  // namespace

std::string learning_curve_header() { return "step,episode,time_s,e_px,de_px,r,sigma,max_abs_w\n"; }

std::string learning_curve_rows(const std::vector<CurveRow>& rows) {
  std::string out;
  out.reserve(rows.size() * 96);
  for (const auto& row : rows) {
    const LearningSample& s = row.sample;
    out += std::to_string(s.step);
    out += ',';
    out += std::to_string(row.episode);
    for (double v : {s.time_s, s.err_px, s.derr_px, s.reinforcement, s.sigma, s.max_abs_weight}) {
      out += ',';
      append_number(out, v);
    }
    out += '\n';
  }
  return out;
}

void read_curve_file(const std::filesystem::path& path, const std::string& header, const std::string& kind,
                     const std::string& what,
                     const std::function<void(const std::vector<double>&, const std::string&)>& row,
                     int nan_column) {
  std::ifstream in(path);
  if (!in) throw CurveFileError(path.string() + ": cannot open the " + what);
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();  // a CRLF file (edited on Windows)
  if (line + "\n" != header) throw CurveFileError(path.string() + ":1: not a " + kind + " header");
  std::vector<double> v;
  for (int no = 2; std::getline(in, line); ++no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string at = path.string() + ":" + std::to_string(no) + ": ";
    std::stringstream ss(line);
    std::string cell;
    v.clear();
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      const double x = std::strtod(cell.c_str(), &end);
      const bool nan_allowed = static_cast<int>(v.size()) == nan_column && std::isnan(x);
      if (cell.empty() || *end != '\0' || !(std::isfinite(x) || nan_allowed))
        throw CurveFileError(at + "'" + cell + "' is not a finite number (column " +
                             std::to_string(v.size() + 1) + ")");
      v.push_back(x);
    }
    row(v, at);
  }
}

std::vector<CurveRow> read_learning_curve(const std::filesystem::path& path) {
  std::vector<CurveRow> rows;
  read_curve_file(
      path, learning_curve_header(), "learning_curve.csv", "learning curve",
      [&](const std::vector<double>& v, const std::string& at) {
        if (v.size() != 8) throw CurveFileError(at + "expected 8 values, got " + std::to_string(v.size()));
        for (const int k : {0, 1})
          if (v[k] < 0 || v[k] != std::floor(v[k]) || v[k] > (k ? 1e8 : 9007199254740992.0))  // 2^53 steps
            throw CurveFileError(at + (k ? "episode must be a whole number from 0 to 1e8"
                                         : "step must be a whole number from 0 to 2^53"));
        for (const int k : {3, 6, 7})
          if (v[k] < 0) throw CurveFileError(at + "e, sigma and max |w| must be >= 0");
        if (!rows.empty() && v[1] < rows.back().episode)
          throw CurveFileError(at + "episode " + std::to_string(static_cast<long long>(v[1])) +
                               " after episode " + std::to_string(rows.back().episode) +
                               ": the rows are not in training order");
        CurveRow r;
        r.sample.step = static_cast<long long>(v[0]);
        r.episode = static_cast<int>(v[1]);
        r.sample.time_s = v[2];
        r.sample.err_px = v[3];
        r.sample.derr_px = v[4];
        r.sample.reinforcement = v[5];
        r.sample.sigma = v[6];
        r.sample.max_abs_weight = v[7];
        rows.push_back(r);
      });
  return rows;
}

CurveFigures curve_figures(const std::vector<CurveRow>& rows) {
  CurveFigures f;
  f.steps = static_cast<long long>(rows.size());
  const std::size_t tenth = std::max<std::size_t>(1, rows.size() / 10);
  if (rows.empty()) return f;
  f.first_mean_err_px = mean_err(rows, 0, std::min(tenth, rows.size()));
  f.last_mean_err_px = mean_err(rows, rows.size() - std::min(tenth, rows.size()), rows.size());
  f.ratio = f.first_mean_err_px > 0 ? f.last_mean_err_px / f.first_mean_err_px : 0.0;
  return f;
}

cv::Mat fig6_panel(const std::vector<CurveRow>& rows, std::size_t n, int window, const std::string& title) {
  Series raw{"e per learning step", {}, {}, cv::Scalar(200, 200, 200)};
  Series med{"moving median (" + std::to_string(window) + " steps)", {}, {}, cv::Scalar(160, 60, 0)};
  const std::size_t stride = std::max<std::size_t>(1, n / 4000);
  const std::size_t half = static_cast<std::size_t>(window / 2);
  std::vector<double> win;
  for (std::size_t i = 0; i < n; i += stride) {
    const double x = static_cast<double>(i + 1);
    raw.x.push_back(x);
    raw.y.push_back(rows[i].sample.err_px);
    const std::size_t a = i > half ? i - half : 0, b = std::min(n, i + half + 1);
    win.clear();
    for (std::size_t k = a; k < b; ++k) win.push_back(rows[k].sample.err_px);
    std::nth_element(win.begin(), win.begin() + static_cast<std::ptrdiff_t>(win.size() / 2), win.end());
    med.x.push_back(x);
    med.y.push_back(win[win.size() / 2]);
  }
  ChartSpec spec;
  spec.title = title;
  spec.x_label = "learning step";
  spec.y_label = "image error e (eq. 14) [px]";
  spec.width = 1000;
  spec.height = 360;
  return draw_line_chart(spec, {raw, med}, {});
}

void write_fig6(const std::vector<CurveRow>& rows, const std::filesystem::path& png, const std::string& title,
                int window) {
  if (rows.empty()) throw std::runtime_error("write_fig6: no learning steps to plot");
  // top: the first steps, where the learning shows; bottom: the whole training
  const std::size_t zoom = std::min<std::size_t>(rows.size(), 5000);
  cv::Mat chart;
  cv::vconcat(
      fig6_panel(rows, zoom, std::max(11, window / 5) | 1,
                 title + ": first " + std::to_string(zoom) + " steps"),
      fig6_panel(rows, rows.size(), window, "the whole training, " + std::to_string(rows.size()) + " steps"),
      chart);
  write_png_atomically(png, chart);
}

}  // namespace vsgrasp::runs
