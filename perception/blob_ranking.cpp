#include "perception/blob_ranking.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace vsgrasp::perception {
namespace {

// The ranking over the candidates i in [first, end) that `counts` admits, by area_of(i).
template <class AreaOf, class Counts>
BlobRanking rank_by_area(int first, int end, AreaOf area_of, Counts counts) {
  BlobRanking r;
  for (int i = first; i < end; ++i) {
    if (!counts(i)) continue;
    const double a = area_of(i);
    if (a > r.largest_area) {
      r.second_area = std::max(r.second_area, r.largest_area);
      r.largest_area = a;
      r.largest = i;
    } else {
      r.second_area = std::max(r.second_area, a);
    }
  }
  return r;
}

}  // namespace

double blob_area(const std::vector<cv::Point>& contour) {
  return cv::contourArea(contour) + 0.5 * cv::arcLength(contour, true);
}

BlobRanking rank_contours(const Contours& contours) {
  return rank_by_area(
      0, static_cast<int>(contours.size()), [&](int i) { return blob_area(contours[i]); },
      [](int) { return true; });
}

BlobRanking rank_outer_contours(const Contours& contours, const std::vector<cv::Vec4i>& hierarchy) {
  return rank_by_area(
      0, static_cast<int>(contours.size()), [&](int i) { return blob_area(contours[i]); },
      [&](int i) { return hierarchy[i][3] < 0; });  // [3] >= 0: a hole
}

BlobRanking rank_components(const cv::Mat& stats, int count) {
  return rank_by_area(
      1, count, [&](int i) { return static_cast<double>(stats.at<int>(i, cv::CC_STAT_AREA)); },
      [](int) { return true; });
}

bool has_hole_over(const Contours& contours, const std::vector<cv::Vec4i>& hierarchy, int outer,
                   double limit_px) {
  for (int c = hierarchy[outer][2]; c >= 0; c = hierarchy[c][0])
    if (blob_area(contours[c]) > limit_px) return true;
  return false;
}

}  // namespace vsgrasp::perception
