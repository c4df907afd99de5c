#include "perception/support_check.h"

#include <cmath>

namespace vsgrasp::perception {

std::optional<bool> on_support(const RgbImageView& image, const cv::Rect& blob_px,
                               const Eigen::Vector3f& support_rgb, double tolerance, double min_fraction) {
  const Eigen::Vector3d support = (support_rgb / support_rgb.sum()).cast<double>();
  const double cx = blob_px.x + 0.5 * (blob_px.width - 1), cy = blob_px.y + 0.5 * (blob_px.height - 1);
  const double hx = blob_px.width, hy = blob_px.height;  // half sides of the box scaled by 2
  constexpr int kPoints = 32;
  int judged = 0, on = 0;
  for (int i = 0; i < kPoints; ++i) {
    // walk the scaled box's perimeter: 8 points per side
    const double t = (i % 8) / 8.0 * 2.0 - 1.0;
    double u = cx, v = cy;
    switch (i / 8) {
      case 0:
        u += t * hx, v -= hy;
        break;
      case 1:
        u += hx, v += t * hy;
        break;
      case 2:
        u -= t * hx, v += hy;
        break;
      default:
        u -= hx, v -= t * hy;
        break;
    }
    const int iu = static_cast<int>(std::lround(u)), iv = static_cast<int>(std::lround(v));
    if (iu < 0 || iv < 0 || iu >= image.width || iv >= image.height) continue;
    const std::uint8_t* p = image.pixel(iu, iv);
    const double s = p[0] + p[1] + p[2];
    if (s < 30) continue;  // black: no chromaticity to judge
    ++judged;
    on += (Eigen::Vector3d(p[0], p[1], p[2]) / s - support).norm() <= tolerance;
  }
  if (judged < 8) return std::nullopt;
  return on >= min_fraction * judged;
}

}  // namespace vsgrasp::perception
