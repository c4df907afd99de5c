// The detectors' blob choice: the largest blob of a segmentation and the size of the second largest (a
// second piece of comparable size means the face is split, e.g. by a finger across it).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace vsgrasp::perception {

using Contours = std::vector<std::vector<cv::Point>>;

/// A contour's size as the detectors count it: its area plus half its perimeter [px] (a pixel blob's
/// contour runs through the boundary pixels' centres).
double blob_area(const std::vector<cv::Point>& contour);

struct BlobRanking {
  int largest = -1;  // index of the largest blob; -1 when there is none
  double largest_area = -1, second_area = 0;

  /// No blob, or the largest below min_area_px: nothing face-sized.
  bool too_small(double min_area_px) const { return largest < 0 || largest_area < min_area_px; }
  /// A second piece larger than `fraction` of the largest and at least min_second_area: the face split.
  bool split(double fraction, double min_second_area) const {
    return second_area > fraction * largest_area && second_area >= min_second_area;
  }
};

/// The largest and second-largest contour by blob_area.
BlobRanking rank_contours(const Contours& contours);
/// The same over the outer contours of a cv::RETR_CCOMP hierarchy (holes passed over).
BlobRanking rank_outer_contours(const Contours& contours, const std::vector<cv::Vec4i>& hierarchy);
/// The same over the labels 1 .. count − 1 of cv::connectedComponentsWithStats by their pixel count.
BlobRanking rank_components(const cv::Mat& stats, int count);

/// Whether an outer contour of a cv::RETR_CCOMP hierarchy has a hole larger than limit_px (blob_area).
bool has_hole_over(const Contours& contours, const std::vector<cv::Vec4i>& hierarchy, int outer,
                   double limit_px);

}  // namespace vsgrasp::perception
