#include "perception/image_undistorter.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace vsgrasp::perception {

ImageUndistorter::ImageUndistorter(const PinholeIntrinsics& k, const std::array<double, 5>& coefficients) {
  check_intrinsics(k);
  const cv::Mat K = (cv::Mat_<double>(3, 3) << k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  const cv::Mat d(1, 5, CV_64F, const_cast<double*>(coefficients.data()));
  cv::initUndistortRectifyMap(K, d, cv::noArray(), K, cv::Size(k.width, k.height), CV_16SC2, map_xy_,
                              map_frac_);
}

void ImageUndistorter::apply(const cv::Mat& distorted, cv::Mat& ideal) const {
  cv::remap(distorted, ideal, map_xy_, map_frac_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
}

}  // namespace vsgrasp::perception
