// The detectors' blob choice: the face is the largest blob of a segmentation (near where the face was last
// seen, when the detector is given that), and the size of the second largest blob near it (a second piece of
// comparable size beside the face means the face is split, e.g. by a finger across it; a blob farther off is
// another object, such as a box of the cube's colour elsewhere on the table).
#pragma once

#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace vsgrasp::perception {

using Contours = std::vector<std::vector<cv::Point>>;

/// A contour's size as the detectors count it: its area plus half its perimeter [px] (a pixel blob's
/// contour runs through the boundary pixels' centres).
double blob_area(const std::vector<cv::Point>& contour);

/// Where the face was last seen (e.g. the tracked corners' centre) and how far from it a blob may lie and
/// still be the face [px, the segmentation's pixels].
struct BlobFocus {
  cv::Point2d centre_px;
  double radius_px = 0;
};

/// Whether a blob, by its bounding box in the segmentation's pixels, sits on the cube's support (the tray;
/// support_check.h); nothing when that cannot be told. Empty: no such test.
using OnSupport = std::function<std::optional<bool>(const cv::Rect&)>;

struct BlobRanking {
  int largest = -1;  // index of the face's blob (the largest candidate); -1 when there is none
  double largest_area = -1, second_area = 0;
  /// Without a focus: every face-sized blob was seen off the support (largest = -1).
  bool none_on_support = false;

  /// No blob, or the largest below min_area_px: nothing face-sized.
  bool too_small(double min_area_px) const { return largest < 0 || largest_area < min_area_px; }
  /// A second piece larger than `fraction` of the largest and at least min_second_area: the face split.
  bool split(double fraction, double min_second_area) const {
    return second_area > fraction * largest_area && second_area >= min_second_area;
  }
};

/// The face: the largest contour by blob_area, among those within focus->radius_px of focus->centre_px
/// when a focus is given and a contour lies there; else, with on_support, among the contours of at least a
/// quarter of the largest's size not seen off the support (none of them: largest -1, none_on_support);
/// else among all.
/// second_area: the largest other contour whose bounding box comes within the face's bounding box's
/// longer side of the face's.
BlobRanking rank_contours(const Contours& contours, const std::optional<BlobFocus>& focus = std::nullopt,
                          const OnSupport& on_support = {});
/// The same over the outer contours of a cv::RETR_CCOMP hierarchy (holes passed over).
BlobRanking rank_outer_contours(const Contours& contours, const std::vector<cv::Vec4i>& hierarchy,
                                const std::optional<BlobFocus>& focus = std::nullopt,
                                const OnSupport& on_support = {});
/// The same over the labels 1 .. count − 1 of cv::connectedComponentsWithStats by their pixel count.
BlobRanking rank_components(const cv::Mat& stats, int count,
                            const std::optional<BlobFocus>& focus = std::nullopt,
                            const OnSupport& on_support = {});

/// A focus in another pixel grid: (centre − offset) / scale, radius / scale.
std::optional<BlobFocus> focus_in(const std::optional<BlobFocus>& focus, cv::Point2d offset,
                                  double scale = 1);

/// Whether an outer contour of a cv::RETR_CCOMP hierarchy has a hole larger than limit_px (blob_area).
bool has_hole_over(const Contours& contours, const std::vector<cv::Vec4i>& hierarchy, int outer,
                   double limit_px);

}  // namespace vsgrasp::perception
