// Lens distortion of a rendered (ideal pinhole) image with OpenCV's radial-tangential model, and the
// check that a set of coefficients keeps the image one-to-one.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "common/pinhole_camera.h"
#include "sim/sensor/sensor_spec.h"

namespace vsgrasp::sensor {

/// Why `d` cannot be a lens of camera `k`: empty when the distortion map is one-to-one over the image
/// (its Jacobian determinant stays positive on a grid over the ideal image, extended by 10 %), else a
/// sentence naming where it folds. Non-finite coefficients fold by definition.
std::optional<std::string> distortion_folds(const PinholeIntrinsics& k, const LensDistortion& d);

/// The camera matrix of `k` for OpenCV (CV_64F 3×3).
cv::Mat camera_matrix(const PinholeIntrinsics& k);

/// Resamples ideal images into distorted ones: pixel (u_d, v_d) of the output takes the ideal image at
/// the point that the lens maps there (cv::undistortPoints, iterated to 1e-6 px), bilinear.
class LensDistorter {
 public:
  /// Throws std::invalid_argument when `d` folds the image (distortion_folds).
  LensDistorter(const PinholeIntrinsics& k, const LensDistortion& d);
  void apply(const cv::Mat& ideal_rgb, cv::Mat& distorted_rgb) const;

 private:
  cv::Mat map_xy_, map_frac_;  // fixed-point maps (cv::convertMaps) for a fast cv::remap
};

}  // namespace vsgrasp::sensor
