#include "runs/report/line_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace vsgrasp::runs {
namespace {

/// A "nice" tick step (1, 2 or 5 times a power of ten) for about `count` ticks over `span`.
double tick_step(double span, int count) {
  const double raw = span / std::max(1, count);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10 * p;
}

std::string format_tick(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
  return text;
}

void put(cv::Mat& img, const std::string& text, cv::Point at, double scale = 0.45,
         cv::Scalar colour = cv::Scalar(40, 40, 40)) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

/// The data ranges mapped onto the plot rectangle.
struct Axes {
  cv::Rect plot;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  double px(double x) const { return plot.x + (x - x0) / (x1 - x0) * plot.width; }
  double py(double y) const { return plot.y + plot.height - (y - y0) / (y1 - y0) * plot.height; }
};

/// x over every series' points, y over values and error bars, from 0 up, with a little room above.
Axes fit_axes(const cv::Rect& plot, const std::vector<Series>& series) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : series) {
    for (size_t i = 0; i < s.x.size(); ++i) {
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      for (const auto* ys : {&s.y, &s.y_low, &s.y_high}) {
        if (i < ys->size() && std::isfinite((*ys)[i])) {
          y0 = std::min(y0, (*ys)[i]);
          y1 = std::max(y1, (*ys)[i]);
        }
      }
    }
  }
  if (!std::isfinite(x0) || x1 <= x0) x0 = 0, x1 = 1;
  if (std::any_of(series.begin(), series.end(), [](const Series& s) { return s.markers; })) {
    const double pad = 0.04 * (x1 - x0);  // markers and error bars clear of the frame
    x0 -= pad;
    x1 += pad;
  }
  if (!std::isfinite(y0)) y0 = 0, y1 = 1;
  y0 = std::min(y0, 0.0);
  if (y1 <= y0) y1 = y0 + 1;
  y1 += 0.05 * (y1 - y0);
  return {plot, x0, x1, y0, y1};
}

/// Bands (phases), labelled at their top; the grid with its ticks; the frame.
void draw_background(cv::Mat& img, const Axes& a, const std::vector<Band>& bands) {
  const cv::Rect& plot = a.plot;
  for (const auto& b : bands) {
    const int l = static_cast<int>(a.px(std::max(b.x0, a.x0))),
              r = static_cast<int>(a.px(std::min(b.x1, a.x1)));
    if (r <= l) continue;
    cv::rectangle(img, cv::Rect(l, plot.y, r - l, plot.height), b.bgr, cv::FILLED);
    if (r - l > 40) put(img, b.label, cv::Point(l + 3, plot.y + 14), 0.4, cv::Scalar(110, 110, 110));
  }
  const double xs = tick_step(a.x1 - a.x0, 10), ys = tick_step(a.y1 - a.y0, 5);
  for (double x = std::ceil(a.x0 / xs) * xs; x <= a.x1 + 1e-9; x += xs) {
    const int u = static_cast<int>(a.px(x));
    cv::line(img, {u, plot.y}, {u, plot.y + plot.height}, cv::Scalar(215, 215, 215));
    put(img, format_tick(x), {u - 8, plot.y + plot.height + 16});
  }
  for (double y = std::ceil(a.y0 / ys) * ys; y <= a.y1 + 1e-9; y += ys) {
    const int v = static_cast<int>(a.py(y));
    cv::line(img, {plot.x, v}, {plot.x + plot.width, v}, cv::Scalar(215, 215, 215));
    put(img, format_tick(y), {8, v + 4});
  }
  cv::rectangle(img, plot, cv::Scalar(90, 90, 90), 1);
}

/// A series' line, its markers and its error bars.
void draw_series(cv::Mat& img, const Axes& a, const Series& s) {
  for (size_t i = 1; i < s.x.size(); ++i) {
    if (!std::isfinite(s.y[i - 1]) || !std::isfinite(s.y[i])) continue;
    cv::line(img, cv::Point2d(a.px(s.x[i - 1]), a.py(s.y[i - 1])), cv::Point2d(a.px(s.x[i]), a.py(s.y[i])),
             s.bgr, 2, cv::LINE_AA);
  }
  for (size_t i = 0; i < s.x.size(); ++i) {
    const cv::Point2d at(a.px(s.x[i]), a.py(s.y[i]));
    if (s.markers && std::isfinite(s.y[i])) cv::circle(img, at, 4, s.bgr, cv::FILLED, cv::LINE_AA);
    if (i >= s.y_low.size() || i >= s.y_high.size()) continue;
    const cv::Point2d lo(at.x, a.py(s.y_low[i])), hi(at.x, a.py(s.y_high[i]));
    cv::line(img, lo, hi, s.bgr, 1, cv::LINE_AA);
    cv::line(img, lo - cv::Point2d(5, 0), lo + cv::Point2d(5, 0), s.bgr, 1, cv::LINE_AA);
    cv::line(img, hi - cv::Point2d(5, 0), hi + cv::Point2d(5, 0), s.bgr, 1, cv::LINE_AA);
  }
}

}  // namespace

cv::Mat draw_line_chart(const ChartSpec& spec, const std::vector<Series>& series,
                        const std::vector<Band>& bands) {
  cv::Mat img(spec.height, spec.width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 70, right = 20, top = 50, bottom = 45;
  const Axes axes =
      fit_axes(cv::Rect(left, top, spec.width - left - right, spec.height - top - bottom), series);
  const cv::Rect& plot = axes.plot;
  draw_background(img, axes, bands);
  for (const auto& s : series) draw_series(img, axes, s);
  // labels and legend
  put(img, spec.title, {left, 20}, 0.55, cv::Scalar(0, 0, 0));
  put(img, spec.x_label, {plot.x + plot.width / 2 - 20, spec.height - 8});
  put(img, spec.y_label, {8, 40});
  int lx = plot.x + plot.width - 10;
  for (auto it = series.rbegin(); it != series.rend(); ++it) {
    int baseline = 0;
    const cv::Size size = cv::getTextSize(it->label, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline);
    lx -= size.width + 30;
    cv::line(img, {lx, 36}, {lx + 20, 36}, it->bgr, 2, cv::LINE_AA);
    put(img, it->label, {lx + 24, 40});
  }
  return img;
}

}  // namespace vsgrasp::runs
