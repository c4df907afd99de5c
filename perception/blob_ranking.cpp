#include "perception/blob_ranking.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace vsgrasp::perception {
namespace {

double distance_to_rect(const cv::Point2d& p, const cv::Rect& r) {
  const double dx = std::max({0.0, r.x - p.x, p.x - (r.x + r.width - 1)});
  const double dy = std::max({0.0, r.y - p.y, p.y - (r.y + r.height - 1)});
  return std::hypot(dx, dy);
}

double gap_between(const cv::Rect& a, const cv::Rect& b) {
  const double dx = std::max(0, std::max(a.x, b.x) - std::min(a.x + a.width, b.x + b.width));
  const double dy = std::max(0, std::max(a.y, b.y) - std::min(a.y + a.height, b.y + b.height));
  return std::hypot(dx, dy);
}

// The ranking over the candidates i in [first, end) that `counts` admits, by area_of(i): the face is the
// largest (near the focus, if any is; else on the support, if any comparable one is), the second the
// largest other within reach of the face's box.
template <class AreaOf, class RectOf, class Counts>
BlobRanking rank_by_area(int first, int end, AreaOf area_of, RectOf rect_of, Counts counts,
                         const std::optional<BlobFocus>& focus, const OnSupport& on_support) {
  const auto near_focus = [&](int i) {
    return distance_to_rect(focus->centre_px, rect_of(i)) <= focus->radius_px;
  };
  bool any_near = false;
  if (focus)
    for (int i = first; i < end && !any_near; ++i) any_near = counts(i) && near_focus(i);
  // without a focus: the comparable blobs not seen off the support
  std::vector<char> allowed;
  if (!any_near && on_support) {
    double largest = 0;
    for (int i = first; i < end; ++i)
      if (counts(i)) largest = std::max(largest, area_of(i));
    allowed.assign(static_cast<std::size_t>(std::max(0, end - first)), 0);
    for (int i = first; i < end; ++i) {
      if (!counts(i) || area_of(i) < 0.25 * largest) continue;
      allowed[static_cast<std::size_t>(i - first)] = on_support(rect_of(i)).value_or(true) ? 1 : 0;
    }
  }
  BlobRanking r;
  for (int i = first; i < end; ++i) {
    if (!counts(i) || (any_near && !near_focus(i))) continue;
    if (!allowed.empty() && !allowed[static_cast<std::size_t>(i - first)]) continue;
    const double a = area_of(i);
    if (a > r.largest_area) {
      r.largest_area = a;
      r.largest = i;
    }
  }
  if (r.largest < 0 && !allowed.empty()) {
    for (int i = first; i < end; ++i) r.none_on_support = r.none_on_support || counts(i);
  }
  if (r.largest < 0) return r;
  const cv::Rect face = rect_of(r.largest);
  const double reach = std::max(face.width, face.height);
  for (int i = first; i < end; ++i) {
    if (i == r.largest || !counts(i) || gap_between(rect_of(i), face) > reach) continue;
    r.second_area = std::max(r.second_area, area_of(i));
  }
  return r;
}

}  // namespace

double blob_area(const std::vector<cv::Point>& contour) {
  return cv::contourArea(contour) + 0.5 * cv::arcLength(contour, true);
}

BlobRanking rank_contours(const Contours& contours, const std::optional<BlobFocus>& focus,
                          const OnSupport& on_support) {
  return rank_by_area(
      0, static_cast<int>(contours.size()), [&](int i) { return blob_area(contours[i]); },
      [&](int i) { return cv::boundingRect(contours[i]); }, [](int) { return true; }, focus, on_support);
}

BlobRanking rank_outer_contours(const Contours& contours, const std::vector<cv::Vec4i>& hierarchy,
                                const std::optional<BlobFocus>& focus, const OnSupport& on_support) {
  return rank_by_area(
      0, static_cast<int>(contours.size()), [&](int i) { return blob_area(contours[i]); },
      [&](int i) { return cv::boundingRect(contours[i]); }, [&](int i) { return hierarchy[i][3] < 0; }, focus,
      on_support);  // [3] >= 0: a hole
}

BlobRanking rank_components(const cv::Mat& stats, int count, const std::optional<BlobFocus>& focus,
                            const OnSupport& on_support) {
  return rank_by_area(
      1, count, [&](int i) { return static_cast<double>(stats.at<int>(i, cv::CC_STAT_AREA)); },
      [&](int i) {
        return cv::Rect(stats.at<int>(i, cv::CC_STAT_LEFT), stats.at<int>(i, cv::CC_STAT_TOP),
                        stats.at<int>(i, cv::CC_STAT_WIDTH), stats.at<int>(i, cv::CC_STAT_HEIGHT));
      },
      [](int) { return true; }, focus, on_support);
}

std::optional<BlobFocus> focus_in(const std::optional<BlobFocus>& focus, cv::Point2d offset, double scale) {
  if (!focus) return std::nullopt;
  return BlobFocus{(focus->centre_px - offset) / scale, focus->radius_px / scale};
}

bool has_hole_over(const Contours& contours, const std::vector<cv::Vec4i>& hierarchy, int outer,
                   double limit_px) {
  for (int c = hierarchy[outer][2]; c >= 0; c = hierarchy[c][0])
    if (blob_area(contours[c]) > limit_px) return true;
  return false;
}

}  // namespace vsgrasp::perception
