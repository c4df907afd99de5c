#include "sim/sensor/motion_blur.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace vsgrasp::sensor {

cv::Mat motion_kernel(const Eigen::Vector2d& shift_px, cv::Point& anchor) {
  // blurred(x) = mean over s ∈ [0, 1] of sharp(x − s·shift): the pixel saw, s of the way back in the
  // exposure, what now lies at x − s·shift. Kernel offsets thus run from 0 to −shift.
  const Eigen::Vector2d segment = -shift_px;
  // kernel cells span every integer offset the segment's bilinear footprint touches
  const int x0 = static_cast<int>(std::floor(std::min(0.0, segment.x())));
  const int x1 = static_cast<int>(std::ceil(std::max(0.0, segment.x())));
  const int y0 = static_cast<int>(std::floor(std::min(0.0, segment.y())));
  const int y1 = static_cast<int>(std::ceil(std::max(0.0, segment.y())));
  cv::Mat k = cv::Mat::zeros(y1 - y0 + 1, x1 - x0 + 1, CV_32F);
  const int samples = std::max(2, static_cast<int>(std::ceil(4.0 * segment.norm())) + 1);
  for (int i = 0; i < samples; ++i) {
    const Eigen::Vector2d p = segment * (static_cast<double>(i) / (samples - 1));
    const double fx = std::floor(p.x()), fy = std::floor(p.y());
    const double ax = p.x() - fx, ay = p.y() - fy;
    const int cx = static_cast<int>(fx) - x0, cy = static_cast<int>(fy) - y0;
    const auto add = [&](int r, int c, double w) {
      if (w > 0) k.at<float>(r, c) += static_cast<float>(w / samples);
    };
    add(cy, cx, (1 - ax) * (1 - ay));
    if (ax > 0) add(cy, cx + 1, ax * (1 - ay));
    if (ay > 0) add(cy + 1, cx, (1 - ax) * ay);
    if (ax > 0 && ay > 0) add(cy + 1, cx + 1, ax * ay);
  }
  anchor = cv::Point(-x0, -y0);
  return k;
}

bool apply_motion_blur(const cv::Mat& src, const Eigen::Vector2d& shift_px, cv::Mat& dst) {
  if (!(shift_px.norm() >= kMinBlurPx)) return false;
  cv::Point anchor;
  const cv::Mat kernel = motion_kernel(shift_px, anchor);
  cv::filter2D(src, dst, -1, kernel, anchor, 0.0, cv::BORDER_REPLICATE);
  return true;
}

}  // namespace vsgrasp::sensor
