#include "runs/report/held_out_curve.h"

#include <charconv>
#include <cmath>
#include <limits>

#include "runs/report/line_chart.h"
#include "runs/report/png_file.h"

namespace vsgrasp::runs {
namespace {

constexpr int kColumns = 6;

void append_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

cv::Mat held_out_panel(const std::vector<HeldOutRow>& rows, bool grasp_rate, const std::string& title) {
  Series s{grasp_rate ? "held-out grasp rate" : "held-out mean e, servoing frames",
           {},
           {},
           grasp_rate ? cv::Scalar(40, 140, 40) : cv::Scalar(160, 60, 0)};
  s.markers = true;
  for (const auto& r : rows) {
    s.x.push_back(static_cast<double>(r.learning_steps));
    s.y.push_back(grasp_rate ? (r.episodes ? 100.0 * r.grasped / r.episodes : std::nan("")) : r.mean_e_px);
  }
  ChartSpec spec;
  spec.title = title;
  spec.x_label = "learning steps of the training (0: the initial net)";
  spec.y_label = grasp_rate ? "grasped [% of held-out episodes]" : "mean e (eq. 14) [px]";
  spec.width = 1000;
  spec.height = 300;
  return draw_line_chart(spec, {s}, {});
}

}  // namespace

std::string held_out_header() {
  return "after_episodes,learning_steps,episodes,grasped,mean_e_px,servo_steps\n";
}

std::string held_out_row_text(const HeldOutRow& r) {
  std::string out = std::to_string(r.after_episodes) + ',' + std::to_string(r.learning_steps) + ',' +
                    std::to_string(r.episodes) + ',' + std::to_string(r.grasped) + ',';
  append_number(out, r.mean_e_px);
  out += ',' + std::to_string(r.servo_steps) + '\n';
  return out;
}

std::vector<HeldOutRow> read_held_out(const std::filesystem::path& path) {
  std::vector<HeldOutRow> rows;
  const auto row = [&](const std::vector<double>& v, const std::string& at) {
    if (v.size() != kColumns)
      throw CurveFileError(at + "expected " + std::to_string(kColumns) + " values, got " +
                           std::to_string(v.size()));
    for (const int k : {0, 1, 2, 3, 5})
      if (v[k] < 0 || v[k] != std::floor(v[k]) || v[k] > 9007199254740992.0)
        throw CurveFileError(at + "column " + std::to_string(k + 1) + " must be a whole number >= 0");
    if (v[3] > v[2]) throw CurveFileError(at + "more episodes grasped than run");
    rows.push_back({static_cast<int>(v[0]), static_cast<long long>(v[1]), static_cast<int>(v[2]),
                    static_cast<int>(v[3]), v[4], static_cast<long long>(v[5])});
  };
  read_curve_file(path, held_out_header(), "held_out.csv", "held-out curve", row, 4);  // mean e NaN: no frame
  return rows;
}

void write_learning_curve_png(const std::vector<HeldOutRow>& held_out, const std::vector<CurveRow>& online,
                              const std::filesystem::path& png, const std::string& title) {
  std::vector<cv::Mat> panels = {held_out_panel(held_out, false, title + ": held-out episodes, net frozen"),
                                 held_out_panel(held_out, true, "held-out grasp rate")};
  if (!online.empty())
    panels.push_back(fig6_panel(
        online, online.size(), 501,
        "on-line e per learning step of the training (" + std::to_string(online.size()) + " steps)"));
  cv::Mat chart;
  cv::vconcat(panels, chart);
  write_png_atomically(png, chart);
}

}  // namespace vsgrasp::runs
