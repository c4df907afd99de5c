// A small line chart drawn with OpenCV (axes, ticks, labels, legend, shaded x-bands), for the per-episode
// plots a person looks at instead of reading trajectory.csv.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace vsgrasp::runs {

struct Series {
  std::string label;
  std::vector<double> x, y;  // NaN y values leave gaps
  cv::Scalar bgr{0, 0, 0};
  /// Optional error bars: y_low[i]..y_high[i] drawn at x[i] (both empty, or as long as y).
  std::vector<double> y_low = {}, y_high = {};
  bool markers = false;  // a dot at every point
};

struct Band {
  double x0 = 0, x1 = 0;
  std::string label;
  cv::Scalar bgr{235, 235, 235};
};

struct ChartSpec {
  std::string title, x_label, y_label;
  int width = 900, height = 300;
};

/// Draws the series (y range from the finite data, x from all series) over the bands.
cv::Mat draw_line_chart(const ChartSpec& spec, const std::vector<Series>& series,
                        const std::vector<Band>& bands);

}  // namespace vsgrasp::runs
