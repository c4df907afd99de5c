#include "perception/model_corner_detector.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "perception/blob_ranking.h"
#include "perception/detector_steps.h"
#include "perception/polygon_geometry.h"

namespace vsgrasp::perception {
namespace {

using geometry::Vec2;
constexpr double kContourSigmaPx = 0.7;  // a binary contour pixel's error (it lies ½ px inside the edge)
constexpr int kMaxCoarsePoints = 60;     // contour points used by the yaw starts
constexpr int kMaxContourPoints = 300;   // ... and by the fit that follows
constexpr int kSubPixelPasses = 2;

// kModel's input check: an image of the intrinsics' size (throws std::invalid_argument).
void check_image_size(const RgbImageView& image, const PinholeIntrinsics& k) {
  if (image.width == k.width && image.height == k.height) return;
  std::ostringstream msg;
  msg << "CornerDetector (kModel): image " << image.width << "x" << image.height << " but intrinsics for "
      << k.width << "x" << k.height;
  throw std::invalid_argument(msg.str());
}

}  // namespace

ModelCornerDetector::ModelCornerDetector(const CornerDetectorOptions& options)
    : options_(options),
      segmenter_(options.shading, options.min_area_px, options.second_blob_fraction,
                 options.min_hole_fraction, options.min_hole_px) {
  segmenter_.set_support_rgb(options.support_rgb);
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

// The fitted cube's top corners in the image, clockwise on screen; false when the pose projects behind
// the camera.
bool ModelCornerDetector::fitted_top(const CuboidView& view, std::vector<Vec2>& top) const {
  std::array<Vec2, 8> px;
  if (!view.project(fit_.pose, px)) return false;
  top.assign(px.begin(), px.begin() + 4);
  if (geometry::signed_area(top) < 0) std::reverse(top.begin(), top.end());
  return true;
}

// The pose from the binary contour, then from the sub-pixel boundary (kSubPixelPasses: profiles across
// the newest outline); false, fit_ at the last good pose, when no pose fits.
bool ModelCornerDetector::fit_pose(const CuboidView& view, const ShadedSegmentation& seg,
                                   const std::vector<cv::Point>& contour, double area_px) {
  const ModelOptions& opt = options_.model;
  contour_.clear();
  for (const cv::Point& p : contour) contour_.emplace_back(p.x, p.y);
  const cv::Moments mo = cv::moments(contour);
  const Vec2 centroid = mo.m00 > 0 ? Vec2(mo.m10 / mo.m00, mo.m01 / mo.m00) : contour_.front();
  fit_ = initial_fit(view, area_px, centroid);
  if (!fit_.ok) return false;
  const SilhouetteSamplerSettings sampler{opt.profile_half_width_px, opt.vertex_exclusion_px,
                                          opt.min_contrast};
  for (int pass = 0; pass < kSubPixelPasses; ++pass) {
    if (!view.silhouette(fit_.pose, hull_)) return false;
    sample_silhouette_edges(seg, hull_, sampler, points_);
    sigma_.resize(points_.px.size());
    for (std::size_t i = 0; i < sigma_.size(); ++i)
      sigma_[i] = std::hypot(points_.sigma_px[i], opt.model_error_px);
    const CuboidFit f = fit_cuboid_pose(view, points_.px, sigma_, fit_.pose);
    if (!f.ok) return false;
    fit_ = f;
  }
  return true;
}

// How well the fitted pose's outline explains the last pass's boundary points: a profile is supported
// when its point lies within max(min_outlier_px, outlier_sigma σ) of the outline (σ: the last pass's noise
// and model error); chi over the supported points. False when the pose has no outline.
bool ModelCornerDetector::outline_support(const CuboidView& view, OutlineSupport& out) {
  const ModelOptions& opt = options_.model;
  if (!view.silhouette(fit_.pose, hull_)) return false;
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
  for (std::size_t e = 0; e < points_.profiles.size(); ++e) {
    const int missing = points_.profiles[e] - supported[e];
    out.profiles += points_.profiles[e];
    out.unsupported += missing;
    if (points_.profiles[e] >= 12 && missing > opt.max_edge_unsupported_fraction * points_.profiles[e])
      out.edge_unsupported = true;
  }
  out.chi = inliers ? std::sqrt(chi_sq / inliers) : 0.0;
  return true;
}

CornerDetection ModelCornerDetector::detect(const RgbImageView& image, const Eigen::Vector3d& up_in_camera) {
  const ModelOptions& opt = options_.model;
  check_image_size(image, opt.intrinsics);
  const CuboidView view(opt.intrinsics, opt.cube_size_m, up_in_camera);
  CornerDetection det = start_detection(image, mask_);
  fit_ = CuboidFit{};

  // 1. silhouette (refusals: nothing found, holes, split) and its largest outer contour
  const ShadedSegmentation& seg = segmenter_.segment_silhouette(image);
  if (!take_segmentation(seg, seg.silhouette, mask_, det)) return det;
  Contours contours;
  cv::findContours(seg.silhouette, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, seg.roi.tl());
  const auto largest = std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) {
    return cv::contourArea(a) < cv::contourArea(b);
  });
  if (largest == contours.end())
    return refused(std::move(det), FaceStatus::kNotFound, "no silhouette contour");
  det.outline = clockwise_hull(*largest);
  const double area = blob_area(*largest);
  det.area_px = static_cast<int>(std::lround(area));

  // 2. the border: a silhouette touching it may continue outside
  if (refuse_cut_by_border(*largest, image, options_.border_margin_px + 1, det)) return det;
  // 3. the cube's pose fitted to the silhouette's outline
  if (!fit_pose(view, seg, *largest, area))
    return refused(std::move(det), FaceStatus::kNotAQuad, "no cube pose fits the silhouette");

  // 4. does the cube alone explain the silhouette? Every profile of the last pass needs a boundary point
  //    that fits the final outline; a finger or the hand in front notches it, another red thing bulges it
  OutlineSupport support;
  if (!outline_support(view, support))
    return refused(std::move(det), FaceStatus::kNotAQuad, "no cube pose fits the silhouette");
  if (support.edge_unsupported || support.profiles == 0 ||
      support.unsupported > opt.max_unsupported_fraction * support.profiles)
    return refused(std::move(det), FaceStatus::kOccluded, "silhouette unlike the cube's outline");
  if (support.chi > opt.max_chi) return refused(std::move(det), FaceStatus::kNotAQuad, "silhouette residual");

  // 5. the fitted top face: in the image, clockwise from the top-left sector's corner (the canonical order)
  std::vector<Vec2> top;
  if (!fitted_top(view, top)) return refused(std::move(det), FaceStatus::kNotAQuad, "silhouette residual");
  if (refuse_corner_outside(top, image, det)) return det;
  const double chi = support.chi;
  const double confidence =
      std::clamp(1.0 - static_cast<double>(support.unsupported) / support.profiles, 0.0, 1.0) /
      (1.0 + std::max(0.0, chi - 1.0) * std::max(0.0, chi - 1.0));
  std::array<double, 4> quality, rms;
  quality.fill(confidence);
  rms.fill(fit_.rms_px);
  report_corners(top, quality, rms, det);
  return det;
}

}  // namespace vsgrasp::perception
