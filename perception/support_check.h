// Whether a blob sits on the support the cube rides on (the tray): the support's colour around it. A box of
// the cube's colour elsewhere on the table has the table around it instead.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>

#include "perception/image_view.h"

namespace vsgrasp::perception {

/// Of 32 points on the blob's bounding box (image pixels) scaled by 2 about its centre, those in the image
/// and not black: true when at least min_fraction of them have a chromaticity within tolerance of
/// support_rgb's (shading scales all channels alike, so shadows on the support keep its chromaticity),
/// false when fewer do. Fewer than 8 such points (the blob fills the view): nothing, no way to tell.
std::optional<bool> on_support(const RgbImageView& image, const cv::Rect& blob_px,
                               const Eigen::Vector3f& support_rgb, double tolerance = 0.07,
                               double min_fraction = 0.5);

}  // namespace vsgrasp::perception
