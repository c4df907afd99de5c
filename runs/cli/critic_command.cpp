#include "runs/cli/critic_command.h"
#include "runs/batch/output_paths.h"
#include "runs/cli/cli_checks.h"

#include "common/assets_dir.h"
#include "common/atomic_file.h"

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "learning/fuzzy_critic.h"

namespace vsgrasp::runs {
namespace {

constexpr int kPlotPx = 420;
constexpr int kLeftPx = 90, kRightPx = 130, kTopPx = 50, kBottomPx = 70;

std::string fmt(double v, const char* f = "%.3g") {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

enum class Align { kLeft, kCentre, kRight };

void put(cv::Mat& img, const std::string& text, cv::Point at, double scale = 0.45,
         Align align = Align::kLeft) {
  int base = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
  if (align == Align::kCentre) at.x -= size.width / 2;
  if (align == Align::kRight) at.x -= size.width;
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
}

// Heat map of values(i, j) = r(x_i, y_j): x to the right, y upwards, colour scale fixed to the output range.
cv::Mat render_png(const std::vector<double>& values, int n, const learning::FuzzyVariableInfo& x,
                   const learning::FuzzyVariableInfo& y, const learning::FuzzyVariableInfo& out,
                   const std::string& title) {
  cv::Mat grey(n, n, CV_8UC1), nan_mask(n, n, CV_8UC1, cv::Scalar(0));
  const double span = out.maximum - out.minimum;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double v = values[static_cast<std::size_t>(i) * n + j];
      const int row = n - 1 - j;  // y up
      if (!std::isfinite(v)) {
        nan_mask.at<uchar>(row, i) = 255;
        grey.at<uchar>(row, i) = 0;
        continue;
      }
      const double t = span > 0 ? std::clamp((v - out.minimum) / span, 0.0, 1.0) : 0.5;
      grey.at<uchar>(row, i) = static_cast<uchar>(std::lround(255.0 * t));
    }
  }
  cv::Mat colour, plot, mask;
  cv::applyColorMap(grey, colour, cv::COLORMAP_VIRIDIS);
  colour.setTo(cv::Scalar(128, 128, 128), nan_mask);
  cv::resize(colour, plot, cv::Size(kPlotPx, kPlotPx), 0, 0, cv::INTER_NEAREST);

  cv::Mat img(kTopPx + kPlotPx + kBottomPx, kLeftPx + kPlotPx + kRightPx, CV_8UC3, cv::Scalar(255, 255, 255));
  plot.copyTo(img(cv::Rect(kLeftPx, kTopPx, kPlotPx, kPlotPx)));
  cv::rectangle(img, cv::Rect(kLeftPx - 1, kTopPx - 1, kPlotPx + 2, kPlotPx + 2), cv::Scalar(0, 0, 0));

  // ticks: 5 per axis, at grid-independent positions over the input ranges (cell centres span the range)
  const double cell = static_cast<double>(kPlotPx) / n;
  for (int t = 0; t <= 4; ++t) {
    const double f = t / 4.0;
    const int px = kLeftPx + static_cast<int>(std::lround(cell / 2 + f * (kPlotPx - cell)));
    const int py = kTopPx + kPlotPx - static_cast<int>(std::lround(cell / 2 + f * (kPlotPx - cell)));
    cv::line(img, {px, kTopPx + kPlotPx}, {px, kTopPx + kPlotPx + 6}, cv::Scalar(0, 0, 0));
    put(img, fmt(x.minimum + f * (x.maximum - x.minimum)), {px, kTopPx + kPlotPx + 22}, 0.45, Align::kCentre);
    cv::line(img, {kLeftPx - 6, py}, {kLeftPx, py}, cv::Scalar(0, 0, 0));
    put(img, fmt(y.minimum + f * (y.maximum - y.minimum)), {kLeftPx - 10, py + 5}, 0.45, Align::kRight);
  }
  put(img, x.name, {kLeftPx + kPlotPx / 2, kTopPx + kPlotPx + 50}, 0.6, Align::kCentre);
  put(img, y.name, {kLeftPx - 12, kTopPx - 12}, 0.6, Align::kRight);
  put(img, title, {kLeftPx + kPlotPx / 2, 24}, 0.55, Align::kCentre);

  // colour bar for the output range
  const int bar_x = kLeftPx + kPlotPx + 30, bar_w = 22;
  for (int py = 0; py < kPlotPx; ++py) {
    cv::Mat g(1, 1, CV_8UC1, cv::Scalar(255 - (255 * py) / (kPlotPx - 1))), c;
    cv::applyColorMap(g, c, cv::COLORMAP_VIRIDIS);
    const cv::Vec3b col = c.at<cv::Vec3b>(0, 0);
    cv::line(img, {bar_x, kTopPx + py}, {bar_x + bar_w, kTopPx + py}, cv::Scalar(col[0], col[1], col[2]));
  }
  cv::rectangle(img, cv::Rect(bar_x, kTopPx, bar_w, kPlotPx), cv::Scalar(0, 0, 0));
  for (int t = 0; t <= 4; ++t) {
    const double f = t / 4.0;
    const int py = kTopPx + kPlotPx - 1 - static_cast<int>(std::lround(f * (kPlotPx - 1)));
    cv::line(img, {bar_x + bar_w, py}, {bar_x + bar_w + 5, py}, cv::Scalar(0, 0, 0));
    put(img, fmt(out.minimum + f * span), {bar_x + bar_w + 8, py + 5});
  }
  put(img, out.name, {bar_x, kTopPx - 10}, 0.6);
  return img;
}

}  // namespace

std::string critic_png_path(const std::string& out_csv) {
  const std::string ext = ".csv";
  if (out_csv.size() >= ext.size() && out_csv.compare(out_csv.size() - ext.size(), ext.size(), ext) == 0)
    return out_csv.substr(0, out_csv.size() - ext.size()) + ".png";
  return out_csv + ".png";
}

void write_critic_surface(const CriticSurfaceOptions& options) {
  if (options.grid < 2) {
    throw std::invalid_argument("vsgrasp critic: --grid must be >= 2, got " + std::to_string(options.grid));
  }
  learning::FuzzyCritic critic = learning::FuzzyCritic::from_file(options.rules_path);
  const std::vector<learning::FuzzyVariableInfo> in = critic.inputs();
  if (in.size() != 2) {
    throw std::invalid_argument("vsgrasp critic: " + options.rules_path + " has " +
                                std::to_string(in.size()) + " input variables, expected 2 (e, de)");
  }
  const learning::FuzzyVariableInfo out = critic.output();
  const int n = options.grid;

  std::vector<double> values(static_cast<std::size_t>(n) * n);
  std::ostringstream csv;
  csv << in[0].name << ',' << in[1].name << ',' << out.name << '\n';
  for (int i = 0; i < n; ++i) {
    const double a = in[0].minimum + (in[0].maximum - in[0].minimum) * i / (n - 1);
    for (int j = 0; j < n; ++j) {
      const double b = in[1].minimum + (in[1].maximum - in[1].minimum) * j / (n - 1);
      const double r = critic.evaluate(a, b);
      values[static_cast<std::size_t>(i) * n + j] = r;
      csv << fmt(a, "%.17g") << ',' << fmt(b, "%.17g") << ',' << fmt(r, "%.17g") << '\n';
    }
  }

  const std::size_t slash = options.rules_path.find_last_of('/');
  const std::string name =
      slash == std::string::npos ? options.rules_path : options.rules_path.substr(slash + 1);
  const cv::Mat img = render_png(values, n, in[0], in[1], out,
                                 out.name + " over (" + in[0].name + ", " + in[1].name + "): " + name);
  std::vector<uchar> png;
  if (!cv::imencode(".png", img, png)) throw std::runtime_error("vsgrasp critic: PNG encoding failed");

  const std::string png_path = critic_png_path(options.out_csv);
  check_not_the_input(options.out_csv, "--out", options.rules_path, "--rules");
  check_not_the_input(png_path, "--out (its .png)", options.rules_path, "--rules");
  prepare_output_file(options.out_csv, "--out");
  prepare_output_file(png_path, "--out (its .png)");
  std::error_code ec;
  // the picture first: if either write fails, neither output is left behind
  write_file_atomically(png_path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  try {
    write_file_atomically(options.out_csv, csv.str());
  } catch (...) {
    std::filesystem::remove(png_path, ec);
    throw;
  }
}

void add_critic_command(CLI::App& app) {
  auto options = std::make_shared<CriticSurfaceOptions>();
  options->rules_path = assets_dir() + "/critic/firl_critic.fll";
  CLI::App* cmd =
      app.add_subcommand("critic", "Evaluate the fuzzy critic on a grid; write CSV + PNG heat map");
  cmd->add_option("--rules", options->rules_path, "FLL rule base (2 inputs, 1 output)")
      ->check(kInputFile)
      ->capture_default_str();
  cmd->add_option("--grid", options->grid, "points per input (N x N grid, endpoints included)")
      ->check(CLI::Range(2, 2000))
      ->capture_default_str();
  cmd->add_option("--out", options->out_csv, "output CSV; the PNG is written beside it (.png)")->required();
  cmd->callback([options]() {
    write_critic_surface(*options);
    std::cout << "wrote " << options->out_csv << " and " << critic_png_path(options->out_csv) << "\n";
  });
}

}  // namespace vsgrasp::runs
