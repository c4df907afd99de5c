#include "sim/sensor/lens_distortion.h"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace vsgrasp::sensor {
namespace {

// The model of sensor_spec.h on normalised coordinates.
cv::Point2d distort(const LensDistortion& d, double x, double y) {
  const double r2 = x * x + y * y;
  const double radial = 1 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
  return {x * radial + 2 * d.p1 * x * y + d.p2 * (r2 + 2 * x * x),
          y * radial + d.p1 * (r2 + 2 * y * y) + 2 * d.p2 * x * y};
}

}  // namespace

cv::Mat camera_matrix(const PinholeIntrinsics& k) {
  return (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
}

std::optional<std::string> distortion_folds(const PinholeIntrinsics& k, const LensDistortion& d) {
  for (double c : d.coefficients())
    if (!std::isfinite(c)) return std::string("a distortion coefficient is not finite");
  // ideal normalised coordinates of the image rectangle, extended by 10 % on each side
  const double x_lo = (-0.1 * k.width - k.cx) / k.fx, x_hi = (1.1 * k.width - k.cx) / k.fx;
  const double y_lo = (-0.1 * k.height - k.cy) / k.fy, y_hi = (1.1 * k.height - k.cy) / k.fy;
  constexpr int kSteps = 64;
  const double hx = (x_hi - x_lo) / kSteps, hy = (y_hi - y_lo) / kSteps;
  for (int i = 0; i <= kSteps; ++i)
    for (int j = 0; j <= kSteps; ++j) {
      const double x = x_lo + i * hx, y = y_lo + j * hy;
      const cv::Point2d p = distort(d, x, y);
      const cv::Point2d dx = (distort(d, x + 1e-4 * hx, y) - p) / (1e-4 * hx);
      const cv::Point2d dy = (distort(d, x, y + 1e-4 * hy) - p) / (1e-4 * hy);
      const double det = dx.x * dy.y - dx.y * dy.x;
      if (!(det > 0.05)) {  // a nearly singular lens squeezes a whole ring onto a line
        std::ostringstream msg;
        msg << "the lens map folds or nearly folds (Jacobian determinant " << det
            << "; a usable lens keeps it above 0.05) at the ideal pixel (" << std::lround(k.fx * x + k.cx)
            << ", " << std::lround(k.fy * y + k.cy)
            << "; the check covers the image and 10 % beyond its border)";
        return msg.str();
      }
    }
  return std::nullopt;
}

LensDistorter::LensDistorter(const PinholeIntrinsics& k, const LensDistortion& d) {
  check_intrinsics(k);
  if (const auto why = distortion_folds(k, d)) throw std::invalid_argument("LensDistorter: " + *why);
  // every output (distorted) pixel's ideal source, through OpenCV's iterative undistortion
  std::vector<cv::Point2f> distorted;
  distorted.reserve(static_cast<std::size_t>(k.width) * k.height);
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) distorted.emplace_back(static_cast<float>(u), static_cast<float>(v));
  std::vector<cv::Point2f> ideal;
  const cv::Mat K = camera_matrix(k);
  const std::array<double, 5> c = d.coefficients();
  cv::undistortPoints(distorted, ideal, K, cv::Mat(1, 5, CV_64F, const_cast<double*>(c.data())),
                      cv::noArray(), K,
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-9));
  const cv::Mat map = cv::Mat(ideal, true).reshape(2, k.height);
  cv::convertMaps(map, cv::noArray(), map_xy_, map_frac_, CV_16SC2);
}

void LensDistorter::apply(const cv::Mat& ideal_rgb, cv::Mat& distorted_rgb) const {
  cv::remap(ideal_rgb, distorted_rgb, map_xy_, map_frac_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
}

}  // namespace vsgrasp::sensor
