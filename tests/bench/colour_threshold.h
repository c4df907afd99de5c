// The floor of corner extraction: one cv::inRange pass, a box about the face colour, over the face's
// region of the same RGB frame at full resolution. A detector that fits the face's edges to sub-pixel
// precision must classify at least every pixel of the face's region; finding that region (the detector
// scans a coarse grid of the whole frame) and everything after the mask (contours, hull, edge fits) is
// work above the floor. A pass over the whole frame is no floor: the detector's coarse scan beats it.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "perception/image_view.h"

namespace vsgrasp::bench {

/// mask = 255 where a pixel of `region` (pixels of `image`) lies in the box face_rgb · 255 ± 51 per
/// channel (face_rgb linear in [0, 1]); else 0. One pass: nothing else reads the image.
inline void colour_threshold(const perception::RgbImageView& image, const cv::Rect& region,
                             const Eigen::Vector3f& face_rgb, cv::Mat& mask) {
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.data),
                    static_cast<std::size_t>(image.stride()));
  const cv::Scalar centre(255.0 * face_rgb.x(), 255.0 * face_rgb.y(), 255.0 * face_rgb.z());
  cv::inRange(rgb(region), centre - cv::Scalar::all(51), centre + cv::Scalar::all(51), mask);
}

}  // namespace vsgrasp::bench
