// Undistortion of camera images with calibrated lens coefficients (OpenCV's radial-tangential model,
// k1, k2, p1, p2, k3): the corner detector then works on an ideal pinhole image with the same intrinsics.
#pragma once

#include <array>
#include <opencv2/core.hpp>

#include "common/pinhole_camera.h"

namespace vsgrasp::perception {

class ImageUndistorter {
 public:
  /// Precomputes the remap (cv::initUndistortRectifyMap, same camera matrix in and out).
  ImageUndistorter(const PinholeIntrinsics& k, const std::array<double, 5>& coefficients);
  /// Undistorts an RGB8 image of the camera's size into `ideal` (bilinear, borders replicated).
  void apply(const cv::Mat& distorted, cv::Mat& ideal) const;

 private:
  cv::Mat map_xy_, map_frac_;
};

}  // namespace vsgrasp::perception
