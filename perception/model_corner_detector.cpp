#include "perception/model_corner_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "perception/face_geometry.h"

namespace vsgrasp::perception {
namespace {

using geometry::Vec2;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kContourSigmaPx = 0.7;  // a binary contour pixel's error (it lies ½ px inside the edge)
constexpr int kMaxCoarsePoints = 60;     // contour points used by the yaw starts
constexpr int kMaxContourPoints = 300;   // ... and by the fit that follows
constexpr int kSubPixelPasses = 2;

}  // namespace

ModelCornerDetector::ModelCornerDetector(const CornerDetectorOptions& options)
    : options_(options),
      segmenter_(options.shading, options.min_area_px, options.second_blob_fraction,
                 options.min_hole_fraction, options.min_hole_px) {
  const ModelOptions& m = options_.model;
  // the view's own checks (intrinsics, size), with a placeholder attitude
  CuboidView(m.intrinsics, m.cube_size_m, Eigen::Vector3d(0, -1, 0));
  if (!(m.profile_half_width_px >= 3 && m.profile_half_width_px <= 16) || !(m.vertex_exclusion_px >= 0) ||
      !(m.min_contrast > 0) || !(m.min_outlier_px > 0) || !(m.outlier_sigma > 0) ||
      !(m.model_error_px >= 0) || !(m.max_unsupported_fraction >= 0 && m.max_unsupported_fraction < 1) ||
      !(m.max_edge_unsupported_fraction >= 0 && m.max_edge_unsupported_fraction < 1) || !(m.max_chi > 0))
    throw std::invalid_argument(
        "CornerDetector (kModel): profile_half_width_px must lie in [3, 16], vertex_exclusion_px >= 0, "
        "min_contrast, min_outlier_px, outlier_sigma, max_chi > 0, model_error_px >= 0 and the unsupported "
        "fractions in [0, 1)");
}

// Every k-th contour point into coarse_, about `count` of them.
void ModelCornerDetector::subsample_contour(std::size_t count) {
  const std::size_t stride = std::max<std::size_t>(1, contour_.size() / count);
  coarse_.clear();
  for (std::size_t i = 0; i < contour_.size(); i += stride) coarse_.push_back(contour_[i]);
}

// The pose from the silhouette's area and centroid (camera height for a top face as large as the whole
// silhouette), at several yaws (the top's symmetry: 90° for a square top, 180° else); the best after a
// few iterations on a subsample of the contour.
CuboidFit ModelCornerDetector::initial_fit(const CuboidView& view, double area_px, const Vec2& centroid) {
  const PinholeIntrinsics& k = view.intrinsics();
  const Eigen::Vector3d& size = view.size_m();
  const double depth = std::sqrt(k.fx * k.fy * size.x() * size.y() / std::max(area_px, 1.0));
  const Eigen::Vector3d ray((centroid.x() - k.cx) / k.fx, (centroid.y() - k.cy) / k.fy, 1.0);
  const double height = std::max(-view.up().dot(ray) * depth, 0.2 * depth);
  subsample_contour(kMaxCoarsePoints);
  const bool square = std::abs(size.x() - size.y()) < 1e-6 * size.x();
  const double span = square ? 0.5 * std::numbers::pi : std::numbers::pi;
  const int starts = square ? 6 : 12;
  CuboidFit best;
  CuboidFitSettings quick;
  quick.huber_k = 2.0;
  quick.max_iterations = 5;
  for (int i = 0; i < starts; ++i) {
    const CuboidPose start = view.pose_on_ray(centroid, height, span * i / starts);
    const CuboidFit f = fit_cuboid_pose(view, coarse_, {}, start, quick);
    if (f.ok && (!best.ok || f.cost < best.cost)) best = f;
  }
  if (!best.ok) return best;
  subsample_contour(kMaxContourPoints);
  sigma_.assign(coarse_.size(), kContourSigmaPx);
  return fit_cuboid_pose(view, coarse_, sigma_, best.pose);
}

CornerDetection ModelCornerDetector::detect(const RgbImageView& image, const Eigen::Vector3d& up_in_camera) {
  const ModelOptions& opt = options_.model;
  const int w = image.width, h = image.height;
  if (w != opt.intrinsics.width || h != opt.intrinsics.height) {
    std::ostringstream msg;
    msg << "CornerDetector (kModel): image " << w << "x" << h << " but intrinsics for "
        << opt.intrinsics.width << "x" << opt.intrinsics.height;
    throw std::invalid_argument(msg.str());
  }
  const CuboidView view(opt.intrinsics, opt.cube_size_m, up_in_camera);
  CornerDetection det;
  for (auto& p : det.px) p = Vec2(kNaN, kNaN);
  fit_ = CuboidFit{};
  mask_.create(h, w, CV_8U);
  mask_.setTo(0);

  // 1. silhouette (refusals: nothing found, holes, split)
  const ShadedSegmentation& seg = segmenter_.segment_silhouette(image);
  det.status = seg.status;
  det.reason = seg.reason;
  if (seg.status != FaceStatus::kFound) return det;
  seg.silhouette.copyTo(mask_(seg.roi));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(seg.silhouette, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, seg.roi.tl());
  const auto largest = std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  det.status = FaceStatus::kNotFound;
  det.reason = "no silhouette contour";
  if (largest == contours.end()) return det;
  std::vector<cv::Point> hull_i;
  cv::convexHull(*largest, hull_i);
  det.outline.clear();
  for (const cv::Point& p : hull_i) det.outline.emplace_back(p.x, p.y);
  if (geometry::signed_area(det.outline) < 0) std::reverse(det.outline.begin(), det.outline.end());
  const double area = cv::contourArea(*largest) + 0.5 * cv::arcLength(*largest, true);
  det.area_px = static_cast<int>(std::lround(area));

  // 2. the border: a silhouette touching it may continue outside
  const cv::Rect box = cv::boundingRect(*largest);
  const int margin = options_.border_margin_px + 1;
  if (box.x < margin || box.y < margin || box.x + box.width > w - margin || box.y + box.height > h - margin) {
    det.status = FaceStatus::kCutByBorder;
    det.reason = "blob touches the image border";
    return det;
  }

  // 3. the pose from the binary contour, then from the sub-pixel boundary (twice: profiles across the
  //    newest outline)
  contour_.clear();
  for (const cv::Point& p : *largest) contour_.emplace_back(p.x, p.y);
  const cv::Moments mo = cv::moments(*largest);
  const Vec2 centroid = mo.m00 > 0 ? Vec2(mo.m10 / mo.m00, mo.m01 / mo.m00) : contour_.front();
  det.status = FaceStatus::kNotAQuad;
  det.reason = "no cube pose fits the silhouette";
  fit_ = initial_fit(view, area, centroid);
  if (!fit_.ok) return det;
  const SilhouetteSamplerSettings sampler{opt.profile_half_width_px, opt.vertex_exclusion_px,
                                          opt.min_contrast};
  for (int pass = 0; pass < kSubPixelPasses; ++pass) {
    if (!view.silhouette(fit_.pose, hull_)) return det;
    sample_silhouette_edges(seg, hull_, sampler, points_);
    sigma_.resize(points_.px.size());
    for (std::size_t i = 0; i < sigma_.size(); ++i)
      sigma_[i] = std::hypot(points_.sigma_px[i], opt.model_error_px);
    const CuboidFit f = fit_cuboid_pose(view, points_.px, sigma_, fit_.pose);
    if (!f.ok) return det;
    fit_ = f;
  }

  // 4. does the cube alone explain the silhouette? Every profile of the last pass needs a boundary point
  //    that fits the final outline; a finger or the hand in front notches it, another red thing bulges it
  if (!view.silhouette(fit_.pose, hull_)) return det;
  outline_residuals(hull_, points_.px, residual_);
  std::vector<int> supported(points_.profiles.size(), 0);
  double chi_sq = 0;
  int inliers = 0;
  for (std::size_t i = 0; i < points_.px.size(); ++i) {
    const double s = sigma_[i];  // the last pass's: noise and model error
    if (std::abs(residual_[i]) > std::max(opt.min_outlier_px, opt.outlier_sigma * s)) continue;
    ++supported[static_cast<std::size_t>(points_.edge[i])];
    chi_sq += (residual_[i] / s) * (residual_[i] / s);
    ++inliers;
  }
  int profiles = 0, unsupported = 0;
  det.status = FaceStatus::kOccluded;
  det.reason = "silhouette unlike the cube's outline";
  for (std::size_t e = 0; e < points_.profiles.size(); ++e) {
    const int missing = points_.profiles[e] - supported[e];
    profiles += points_.profiles[e];
    unsupported += missing;
    if (points_.profiles[e] >= 12 && missing > opt.max_edge_unsupported_fraction * points_.profiles[e])
      return det;
  }
  if (profiles == 0 || unsupported > opt.max_unsupported_fraction * profiles) return det;
  const double chi = inliers ? std::sqrt(chi_sq / inliers) : 0.0;
  det.status = FaceStatus::kNotAQuad;
  det.reason = "silhouette residual";
  if (chi > opt.max_chi) return det;

  // 5. the fitted top face: in the image, clockwise from the top-left sector's corner (the canonical order)
  std::array<Vec2, 8> px;
  if (!view.project(fit_.pose, px)) return det;
  std::vector<Vec2> top(px.begin(), px.begin() + 4);
  if (geometry::signed_area(top) < 0) std::reverse(top.begin(), top.end());
  for (const Vec2& p : top)
    if (!in_image(opt.intrinsics, p)) {
      det.status = FaceStatus::kCutByBorder;
      det.reason = "a corner lies outside the image";
      return det;
    }
  const int first = geometry::first_corner(top.data());
  const double confidence = std::clamp(1.0 - static_cast<double>(unsupported) / profiles, 0.0, 1.0) /
                            (1.0 + std::max(0.0, chi - 1.0) * std::max(0.0, chi - 1.0));
  for (int k = 0; k < 4; ++k) {
    det.px[k] = top[static_cast<std::size_t>((first + k) % 4)];
    det.visible[k] = true;
    det.confidence[k] = confidence;
    det.edge_rms_px[k] = fit_.rms_px;
  }
  det.complete = true;
  det.status = FaceStatus::kFound;
  det.reason = {};
  return det;
}

}  // namespace vsgrasp::perception
