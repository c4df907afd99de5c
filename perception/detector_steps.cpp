#include "perception/detector_steps.h"

#include <algorithm>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace vsgrasp::perception {

using geometry::Vec2;

CornerDetection start_detection(const RgbImageView& image, cv::Mat& mask) {
  CornerDetection det;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (auto& p : det.px) p = Vec2(kNaN, kNaN);
  mask.create(image.height, image.width, CV_8U);
  mask.setTo(0);
  return det;
}

bool take_segmentation(const ShadedSegmentation& seg, const cv::Mat& roi_mask, cv::Mat& mask,
                       CornerDetection& det) {
  det.status = seg.status;
  det.reason = seg.reason;
  if (seg.status != FaceStatus::kFound) return false;
  roi_mask.copyTo(mask(seg.roi));
  return true;
}

std::vector<Vec2> clockwise_hull(const std::vector<cv::Point>& contour) {
  std::vector<cv::Point> hull_i;
  cv::convexHull(contour, hull_i);
  std::vector<Vec2> hull;
  for (const cv::Point& p : hull_i) hull.emplace_back(p.x, p.y);
  if (geometry::signed_area(hull) < 0) std::reverse(hull.begin(), hull.end());  // clockwise on screen
  return hull;
}

bool refuse_cut_by_border(const std::vector<cv::Point>& contour, const RgbImageView& image, int margin_px,
                          CornerDetection& det) {
  const cv::Rect box = cv::boundingRect(contour);
  const int w = image.width, h = image.height, m = margin_px;
  if (box.x < m || box.y < m || box.x + box.width > w - m || box.y + box.height > h - m)
    return refuse(det, FaceStatus::kCutByBorder, "blob touches the image border");
  return false;
}

bool refuse_corner_outside(std::span<const Vec2> corners, const RgbImageView& image, CornerDetection& det) {
  const int w = image.width, h = image.height;
  for (const Vec2& c : corners)
    if (c.x() < 0 || c.y() < 0 || c.x() > w - 1 || c.y() > h - 1)
      return refuse(det, FaceStatus::kCutByBorder, "a corner lies outside the image");
  return false;
}

bool initial_quad(const std::vector<Vec2>& hull, double corner_exclusion_px, std::vector<Vec2>& quad,
                  CornerDetection& det) {
  if (hull.size() < 4) {
    refuse(det, FaceStatus::kNotAQuad, "hull has fewer than 4 vertices");
    return false;
  }
  quad = geometry::max_area_quad(hull);
  const double min_edge = 2.0 * corner_exclusion_px + 4.0;
  for (int k = 0; k < 4; ++k)
    if ((quad[(k + 1) % 4] - quad[k]).norm() < min_edge) {
      refuse(det, FaceStatus::kNotAQuad, "quad edge too short");
      return false;
    }
  return true;
}

void report_corners(std::span<const Vec2> quad, const std::array<double, 4>& edge_quality,
                    const std::array<double, 4>& edge_rms_px, CornerDetection& det) {
  const int first = geometry::first_corner(quad.data());
  for (int k = 0; k < 4; ++k) {
    const int src = (first + k) % 4;
    det.px[k] = quad[src];
    det.visible[k] = true;
    det.confidence[k] = std::min(edge_quality[(src + 3) % 4], edge_quality[src]);
    det.edge_rms_px[k] = edge_rms_px[src];
  }
  det.complete = true;
  det.status = FaceStatus::kFound;
  det.reason = {};
}

}  // namespace vsgrasp::perception
