// Exposure-time motion blur as one linear kernel for the whole image: the image content moves by
// `shift_px` during the exposure, and each pixel averages the sharp image along that segment.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>

namespace vsgrasp::sensor {

/// Shifts below this length [px] leave the image as it is (blur below 1/10 px is invisible at 8 bits).
inline constexpr double kMinBlurPx = 0.1;

/// The correlation kernel of a uniform motion where image content at the exposure's start lay at
/// +shift_px from where it is at its end: offsets on the segment from (0, 0) to −shift_px, sampled every
/// ¼ px and splatted bilinearly; weights sum to 1. `anchor` receives the kernel cell of offset (0, 0).
cv::Mat motion_kernel(const Eigen::Vector2d& shift_px, cv::Point& anchor);

/// Blurs an RGB8 image into `dst` (reallocated only when its size changes); borders replicate the edge
/// pixels. Returns false, and leaves `dst` alone, for shifts shorter than kMinBlurPx.
bool apply_motion_blur(const cv::Mat& src, const Eigen::Vector2d& shift_px, cv::Mat& dst);

}  // namespace vsgrasp::sensor
