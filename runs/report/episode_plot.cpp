#include "runs/report/episode_plot.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "runs/report/line_chart.h"
#include "runs/report/png_file.h"
#include "runs/report/trajectory_schema.h"

namespace vsgrasp::runs {
namespace {

struct Table {
  std::map<std::string, size_t> column;
  std::vector<std::vector<std::string>> rows;

  size_t index(const std::string& name, const std::filesystem::path& file) const {
    const auto it = column.find(name);
    if (it == column.end()) throw std::runtime_error(file.string() + ": no column '" + name + "'");
    return it->second;
  }
  std::vector<double> numbers(const std::string& name, const std::filesystem::path& file) const {
    const size_t c = index(name, file);
    std::vector<double> out;
    out.reserve(rows.size());
    for (const auto& r : rows) out.push_back(c < r.size() ? std::strtod(r[c].c_str(), nullptr) : NAN);
    return out;
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) out.push_back(cell);
  return out;
}

Table read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  Table t;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(file.string() + ": empty");
  const auto header = split(line);
  for (size_t i = 0; i < header.size(); ++i) t.column[header[i]] = i;
  while (std::getline(in, line)) t.rows.push_back(split(line));
  return t;
}

std::vector<Band> phase_bands(const Table& t, const std::vector<double>& time,
                              const std::filesystem::path& file) {
  const size_t c = t.index(trajectory::kPhase, file);
  const cv::Scalar shades[2] = {cv::Scalar(248, 240, 232), cv::Scalar(232, 244, 248)};
  std::vector<Band> bands;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const std::string& phase = t.rows[i][c];
    if (bands.empty() || bands.back().label != phase) {
      if (!bands.empty()) bands.back().x1 = time[i];
      bands.push_back(Band{time[i], time[i], phase, shades[bands.size() % 2]});
    }
  }
  if (!bands.empty()) bands.back().x1 = time.back();
  return bands;
}

// interception: how far the planned meeting point lies from where the cube really is at the meeting time
// (ground truth, from the rows at that time), beside the planner's own 1 sigma; empty without a meeting
cv::Mat meeting_chart(const Table& t, const std::vector<double>& time, const std::filesystem::path& file,
                      const std::vector<Band>& bands) {
  const auto mx = t.numbers(trajectory::kMeetX, file), my = t.numbers(trajectory::kMeetY, file),
             mt = t.numbers(trajectory::kMeetT, file), ms = t.numbers(trajectory::kMeetSigma, file);
  const auto cx = t.numbers(trajectory::kCubeX, file), cy = t.numbers(trajectory::kCubeY, file);
  std::vector<double> miss(time.size(), NAN), sigma(time.size(), NAN), ahead(time.size(), NAN);
  bool any = false;
  for (size_t i = 0; i < time.size(); ++i) {
    if (!std::isfinite(mt[i])) continue;
    const auto at = std::lower_bound(time.begin(), time.end(), mt[i]);
    if (at == time.end()) continue;  // the episode ended before the meeting time
    const size_t k = static_cast<size_t>(at - time.begin());
    miss[i] = 1e3 * std::hypot(mx[i] - cx[k], my[i] - cy[k]);
    sigma[i] = 1e3 * ms[i];
    ahead[i] = 1e3 * (mt[i] - time[i]) / 10.0;
    any = true;
  }
  if (!any) return {};
  ChartSpec spec{"interception: the planned meeting point", "time [s]", "mm"};
  return draw_line_chart(
      spec,
      {Series{"meeting point vs the cube then (ground truth)", time, miss, cv::Scalar(40, 40, 200)},
       Series{"its 1 sigma (the planner's)", time, sigma, cv::Scalar(160, 120, 20)},
       Series{"time to the meeting [10 ms]", time, ahead, cv::Scalar(90, 160, 90)}},
      bands);
}

}  // namespace

void write_episode_plot(const std::filesystem::path& trajectory_csv, const std::filesystem::path& png) {
  const Table t = read_csv(trajectory_csv);
  const auto time = t.numbers(trajectory::kTime, trajectory_csv);
  const auto bands = phase_bands(t, time, trajectory_csv);

  const std::string episode = trajectory_csv.parent_path().filename().string();
  ChartSpec errors{episode + ": image error (eq. 14) and corner detection error", "time [s]", "px"};
  const cv::Mat top = draw_line_chart(
      errors,
      {Series{"image error e", time, t.numbers(trajectory::kImageErrorPx, trajectory_csv),
              cv::Scalar(200, 60, 20)},
       Series{"detected vs true corners", time, t.numbers(trajectory::kDetectionErrorPx, trajectory_csv),
              cv::Scalar(30, 140, 30)}},
      bands);

  const auto tx = t.numbers(trajectory::kTcpX, trajectory_csv),
             ty = t.numbers(trajectory::kTcpY, trajectory_csv),
             tz = t.numbers(trajectory::kTcpZ, trajectory_csv);
  const auto cx = t.numbers(trajectory::kCubeX, trajectory_csv),
             cy = t.numbers(trajectory::kCubeY, trajectory_csv),
             cz = t.numbers(trajectory::kCubeZ, trajectory_csv);
  std::vector<double> horizontal(time.size()), height(time.size());
  for (size_t i = 0; i < time.size(); ++i) {
    horizontal[i] = 1e3 * std::hypot(tx[i] - cx[i], ty[i] - cy[i]);
    height[i] = 1e3 * (tz[i] - cz[i]);
  }
  ChartSpec geometry{"TCP relative to the cube centre (ground truth)", "time [s]", "mm"};
  const cv::Mat bottom =
      draw_line_chart(geometry,
                      {Series{"horizontal distance", time, horizontal, cv::Scalar(180, 30, 160)},
                       Series{"height above", time, height, cv::Scalar(20, 120, 220)}},
                      bands);
  cv::Mat both;
  cv::vconcat(top, bottom, both);
  if (cv::Mat meeting = meeting_chart(t, time, trajectory_csv, bands); !meeting.empty())
    cv::vconcat(both, meeting, both);
  write_png_atomically(png, both);
}

}  // namespace vsgrasp::runs
