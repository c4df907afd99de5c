#include "perception/shaded_corner_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "perception/face_geometry.h"

namespace vsgrasp::perception {
namespace {

using geometry::Vec2;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kMaskInsetPx = 2;
constexpr double kMaxProbeReach = 30.0;  // how far the occluder probe looks for the cube's outline [px]

}  // namespace

ShadedCornerDetector::ShadedCornerDetector(const CornerDetectorOptions& options)
    : options_(options),
      segmenter_(options.shading, options.min_area_px, options.second_blob_fraction,
                 options.min_hole_fraction, options.min_hole_px),
      refiner_(options.shading) {}

CornerDetection ShadedCornerDetector::detect(const RgbImageView& image) {
  const ShadingOptions& opt = options_.shading;
  const int w = image.width, h = image.height;
  CornerDetection det;
  for (auto& p : det.px) p = Vec2(kNaN, kNaN);
  mask_.create(h, w, CV_8U);
  mask_.setTo(0);

  // 1. silhouette and top face (refusals: nothing found, holes, split)
  const ShadedSegmentation& seg = segmenter_.segment(image);
  det.status = seg.status;
  det.reason = seg.reason;
  if (seg.status != FaceStatus::kFound) return det;
  seg.top.copyTo(mask_(seg.roi));
  det.area_px = static_cast<int>(std::lround(seg.top_area_px));
  std::vector<cv::Point> hull_i;
  cv::convexHull(seg.top_contour, hull_i);
  std::vector<Vec2> hull;
  for (const cv::Point& p : hull_i) hull.emplace_back(p.x, p.y);
  if (geometry::signed_area(hull) < 0) std::reverse(hull.begin(), hull.end());  // clockwise on screen
  det.outline = hull;

  // 2. the border: a top face touching it may continue outside (the mask lies up to ~2 px inside the
  //    face's outline under blur, hence the wider margin)
  const cv::Rect box = cv::boundingRect(seg.top_contour);
  const int m = options_.border_margin_px + kMaskInsetPx;
  if (box.x < m || box.y < m || box.x + box.width > w - m || box.y + box.height > h - m) {
    det.status = FaceStatus::kCutByBorder;
    det.reason = "blob touches the image border";
    return det;
  }

  // 3. initial quadrilateral from the hull
  det.status = FaceStatus::kNotAQuad;
  det.reason = "hull has fewer than 4 vertices";
  if (hull.size() < 4) return det;
  const std::vector<Vec2> q0 = geometry::max_area_quad(hull);
  std::array<Vec2, 4> quad{q0[0], q0[1], q0[2], q0[3]};
  const std::array<Vec2, 4> initial = quad;
  const double min_edge = 2.0 * opt.corner_exclusion_px + 4.0;
  det.reason = "quad edge too short";
  for (int k = 0; k < 4; ++k)
    if ((quad[(k + 1) % 4] - quad[k]).norm() < min_edge) return det;

  // 4. sub-pixel edges from grey levels
  std::array<RefinedEdge, 4> edges;
  if (!refiner_.refine(seg, quad, edges, det.reason)) {
    if (det.reason == GreyEdgeRefiner::kGaps) det.status = FaceStatus::kOccluded;  // an edge lost its step
    return det;
  }
  std::vector<Vec2> refined(quad.begin(), quad.end());
  det.reason = "refined quad not clockwise";
  if (geometry::signed_area(refined) <= 0) return det;
  // a refinement that ran away (the hull's corners may be blunt by a few pixels: blur, clipped highlights)
  det.reason = "refined corner far from the outline";
  double shortest = 1e9;
  for (int k = 0; k < 4; ++k) shortest = std::min(shortest, (initial[(k + 1) % 4] - initial[k]).norm());
  const double far = std::max(2.0 * opt.search_half_width_px, 0.25 * shortest);
  for (int k = 0; k < 4; ++k)
    if ((quad[k] - initial[k]).norm() > far) return det;

  for (int k = 0; k < 4; ++k)
    if (quad[k].x() < 0 || quad[k].y() < 0 || quad[k].x() > w - 1 || quad[k].y() > h - 1) {
      det.status = FaceStatus::kCutByBorder;
      det.reason = "a corner lies outside the image";
      return det;
    }

  // 5. is the outline a clean quad? Gaps, outliers and residuals for the noise, then gripper-like pixels
  //    just outside the edges, then a single step at every edge (not a side face as bright as the top
  //    left in with it).
  det.status = FaceStatus::kOccluded;
  for (int k = 0; k < 4; ++k) {
    const RefinedEdge& e = edges[k];
    const int total = e.fit.points + e.fit.missing;
    if (e.fit.missing > opt.max_missing_fraction * total) {
      det.reason = "edge gaps";
      return det;
    }
    if (e.outliers > opt.max_outlier_fraction * e.fit.points || e.chi > opt.max_edge_chi) {
      det.reason = "edge residual";
      return det;
    }
  }
  for (int k = 0; k < 4; ++k) {
    const Vec2 a = quad[k], b = quad[(k + 1) % 4];
    const double len = (b - a).norm();
    const Vec2 d = (b - a) / len, n(d.y(), -d.x());
    int run = 0, longest = 0;
    for (double t = 0.0; t <= len; t += 2.0) {
      // past the cube: the first pixel outside the silhouette along the normal (beyond a side face's band,
      // whose blur with the cube's bluish shadow can look grey), then the mean smoothed colour at three
      // depths from occluder_probe_px − 2 on
      const Vec2 base = a + t * d;
      const auto at = [&](double depth, int& x, int& y) {
        const Vec2 p = base + depth * n;
        x = static_cast<int>(std::lround(p.x())) - seg.roi.x;
        y = static_cast<int>(std::lround(p.y())) - seg.roi.y;
        return x >= 0 && y >= 0 && x < seg.roi.width && y < seg.roi.height;
      };
      int x = 0, y = 0;
      double exit = 0;
      for (double depth = 1.0; depth <= kMaxProbeReach; depth += 1.0) {
        exit = depth;
        if (!at(depth, x, y) || !seg.silhouette.at<std::uint8_t>(y, x)) break;
      }
      Eigen::Vector3f mean = Eigen::Vector3f::Zero();
      int count = 0;
      for (int j = 0; j < 3; ++j) {
        if (!at(exit + opt.occluder_probe_px - 2.0 + j, x, y)) continue;
        const float* c = seg.smoothed.ptr<float>(y) + 3 * x;
        mean += Eigen::Vector3f(c[0], c[1], c[2]);
        ++count;
      }
      const bool dark =
          count > 0 && segmenter_.is_occluder(mean.x() / count, mean.y() / count, mean.z() / count);
      run = dark ? run + 1 : 0;
      longest = std::max(longest, run);
    }
    if (longest > opt.max_dark_samples) {
      det.reason = "dark occluder next to an edge";
      return det;
    }
  }
  det.status = FaceStatus::kNotAQuad;
  det.reason = "side face as bright as the top";
  for (int k = 0; k < 4; ++k)
    if (edges[k].side_k == 0 && std::abs(edges[k].asymmetry) > opt.max_edge_asymmetry) return det;
  // a quad whose mean edge lengths, pair against pair, differ from the top's known aspect by more than
  // max_aspect_deviation is part of the top (a shadow edge across it), not the top
  if (opt.top_aspect > 0) {
    const auto len = [&](int k) { return (quad[(k + 1) % 4] - quad[k]).norm(); };
    const double pair_a = len(0) + len(2), pair_b = len(1) + len(3);
    const double r = std::max(pair_a, pair_b) / std::min(pair_a, pair_b);
    if (std::max(r / opt.top_aspect, opt.top_aspect / r) > opt.max_aspect_deviation) {
      det.reason = "outline unlike the top face's shape";
      return det;
    }
  }

  // 6. order: clockwise on screen from the top-left sector's corner (the canonical order); confidence from
  // the two edges at each corner
  //    (falls with the normalised residual above 1 and with < 10 support points)
  const int first = geometry::first_corner(quad.data());
  const auto edge_quality = [](const RefinedEdge& e) {
    const double excess = std::max(0.0, e.chi - 1.0);
    return std::min(1.0, e.fit.points / 10.0) / (1.0 + excess * excess);
  };
  for (int k = 0; k < 4; ++k) {
    const int src = (first + k) % 4;
    det.px[k] = quad[src];
    det.visible[k] = true;
    det.confidence[k] = std::min(edge_quality(edges[(src + 3) % 4]), edge_quality(edges[src]));
    det.edge_rms_px[k] = edges[src].fit.rms_px;
  }
  det.complete = true;
  det.status = FaceStatus::kFound;
  det.reason = {};
  return det;
}

}  // namespace vsgrasp::perception
