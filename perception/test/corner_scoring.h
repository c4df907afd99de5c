// Scoring a corner detector against known corners: per-corner errors of a detection (matched by nearest),
// and found / RMS / max / refusal counts over a set of synthetic lit images.
#pragma once

#include <Eigen/Core>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "perception/corner_detection.h"
#include "perception/test/lit_cube_image.h"

namespace vsgrasp::perception::test {

/// Per-corner errors [px] of a complete detection against the true corners (matched by nearest); empty
/// when the matching is not one-to-one.
inline std::vector<double> corner_errors(const CornerDetection& det,
                                         const std::array<Eigen::Vector2d, 4>& truth) {
  std::vector<double> err;
  std::array<bool, 4> used{};
  for (int k = 0; k < 4; ++k) {
    int best = 0;
    for (int j = 1; j < 4; ++j)
      if ((det.px[j] - truth[k]).norm() < (det.px[best] - truth[k]).norm()) best = j;
    if (used[best]) return {};
    used[best] = true;
    err.push_back((det.px[best] - truth[k]).norm());
  }
  return err;
}

struct Accuracy {
  int views = 0, found = 0;
  double rms = 0, max = 0, ms_per_frame = 0;
  std::map<std::string, int> refused;  // status: reason → count
};

/// Runs `detect` on every image and scores the complete detections against image.top_px.
inline Accuracy measure(const std::vector<LitCubeImage>& images,
                        const std::function<CornerDetection(const LitCubeImage&)>& detect) {
  Accuracy a;
  double ss = 0, seconds = 0;
  int n = 0;
  for (const LitCubeImage& img : images) {
    const auto t0 = std::chrono::steady_clock::now();
    const CornerDetection det = detect(img);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++a.views;
    if (!det.complete) {
      std::string key(to_string(det.status));
      key += ": ";
      key += det.reason;
      ++a.refused[key];
      continue;
    }
    const std::vector<double> e = corner_errors(det, img.top_px);
    if (e.size() != 4) {
      ++a.refused["corners not one-to-one with the truth"];
      continue;
    }
    ++a.found;
    for (double x : e) {
      ss += x * x;
      a.max = std::max(a.max, x);
      ++n;
    }
  }
  a.rms = n ? std::sqrt(ss / n) : 0.0;
  a.ms_per_frame = 1e3 * seconds / std::max(1, a.views);
  return a;
}

inline std::string describe(const Accuracy& a) {
  std::ostringstream s;
  s << "found " << a.found << "/" << a.views << ", RMS " << a.rms << " px, max " << a.max << " px, "
    << a.ms_per_frame << " ms/frame";
  for (const auto& [why, count] : a.refused) s << "; " << count << "× " << why;
  return s.str();
}

}  // namespace vsgrasp::perception::test
