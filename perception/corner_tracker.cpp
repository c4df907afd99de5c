#include "perception/corner_tracker.h"

#include <algorithm>
#include <limits>

namespace vsgrasp::perception {

CornerDetection CornerTracker::update(const CornerDetection& detection,
                                      const std::optional<std::array<Eigen::Vector2d, 4>>& predicted) {
  if (!detection.complete) {
    if (++lost_frames_ > options_.max_lost_frames) reset();
    return detection;
  }
  lost_frames_ = 0;
  int shift = 0;
  const std::array<Eigen::Vector2d, 4>* ref =
      predicted ? &*predicted : (has_reference_ ? &reference_ : nullptr);
  if (ref != nullptr) {
    double best = std::numeric_limits<double>::infinity();
    for (int s = 0; s < 4; ++s) {
      double cost = 0;
      for (int k = 0; k < 4; ++k) cost += (detection.px[(k + s) % 4] - (*ref)[k]).squaredNorm();
      if (cost < best) {
        best = cost;
        shift = s;
      }
    }
  }
  CornerDetection out = detection;
  for (int k = 0; k < 4; ++k) {
    const int src = (k + shift) % 4;
    out.px[k] = detection.px[src];
    out.visible[k] = detection.visible[src];
    out.confidence[k] = detection.confidence[src];
    out.edge_rms_px[k] = detection.edge_rms_px[src];  // edge k runs from corner k to corner k+1
  }
  reference_ = out.px;
  has_reference_ = true;
  last_shift_ = shift;
  return out;
}

std::optional<BlobFocus> face_focus(const CornerTracker& tracker) {
  if (!tracker.has_reference()) return std::nullopt;
  const auto& c = tracker.reference();
  const Eigen::Vector2d centre = 0.25 * (c[0] + c[1] + c[2] + c[3]);
  const double diagonal = std::max((c[0] - c[2]).norm(), (c[1] - c[3]).norm());
  return BlobFocus{cv::Point2d(centre.x(), centre.y()), diagonal};
}

void CornerTracker::reset() {
  has_reference_ = false;
  lost_frames_ = 0;
  last_shift_ = 0;
}

}  // namespace vsgrasp::perception
