#include "perception/shaded_corner_detector.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "perception/detector_steps.h"
#include "perception/polygon_geometry.h"

namespace vsgrasp::perception {
namespace {

using geometry::Vec2;
constexpr int kMaskInsetPx = 2;
constexpr double kMaxProbeReach = 30.0;  // how far the occluder probe looks for the cube's outline [px]

// A refinement that ran away: a corner moved further from the hull's than 2 search half-widths or a
// quarter of the shortest hull quad edge (the hull's corners may be blunt by a few pixels: blur, clipped
// highlights).
bool ran_away(const std::array<Vec2, 4>& initial, const std::array<Vec2, 4>& quad, int search_half_width_px) {
  double shortest = 1e9;
  for (int k = 0; k < 4; ++k) shortest = std::min(shortest, (initial[(k + 1) % 4] - initial[k]).norm());
  const double far = std::max(2.0 * search_half_width_px, 0.25 * shortest);
  for (int k = 0; k < 4; ++k)
    if ((quad[k] - initial[k]).norm() > far) return true;
  return false;
}

// Refuses (kOccluded) an edge with gaps, too many outliers or a residual above the noise's.
bool refuse_unclean_edges(const std::array<RefinedEdge, 4>& edges, const ShadingOptions& opt,
                          CornerDetection& det) {
  for (const RefinedEdge& e : edges) {
    const int total = e.fit.points + e.fit.missing;
    if (e.fit.missing > opt.max_missing_fraction * total)
      return refuse(det, FaceStatus::kOccluded, "edge gaps");
    if (e.outliers > opt.max_outlier_fraction * e.fit.points || e.chi > opt.max_edge_chi)
      return refuse(det, FaceStatus::kOccluded, "edge residual");
  }
  return false;
}

// The longest run of gripper-like probes along the edge a → b, one probe every 2 px: past the cube, the
// first pixel outside the silhouette along the normal (beyond a side face's band, whose blur with the
// cube's bluish shadow can look grey), then the mean smoothed colour at three depths from
// occluder_probe_px − 2 on.
int longest_dark_run(const ShadedSegmentation& seg, const ShadedFaceSegmenter& segmenter,
                     const ShadingOptions& opt, const Vec2& a, const Vec2& b) {
  const double len = (b - a).norm();
  const Vec2 d = (b - a) / len, n(d.y(), -d.x());
  int run = 0, longest = 0;
  for (double t = 0.0; t <= len; t += 2.0) {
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
        count > 0 && segmenter.is_occluder(mean.x() / count, mean.y() / count, mean.z() / count);
    run = dark ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return longest;
}

// A quad whose mean edge lengths, pair against pair, differ from the top's known aspect by more than
// max_aspect_deviation is part of the top (a shadow edge across it), not the top.
bool unlike_top_aspect(const std::array<Vec2, 4>& quad, const ShadingOptions& opt) {
  if (!(opt.top_aspect > 0)) return false;
  const auto len = [&](int k) { return (quad[(k + 1) % 4] - quad[k]).norm(); };
  const double pair_a = len(0) + len(2), pair_b = len(1) + len(3);
  const double r = std::max(pair_a, pair_b) / std::min(pair_a, pair_b);
  return std::max(r / opt.top_aspect, opt.top_aspect / r) > opt.max_aspect_deviation;
}

// Refuses an outline that is not the clean top face: edge gaps, outliers or residuals for the noise, then
// gripper-like pixels just outside the edges (kOccluded); then a side face as bright as the top left in
// with it (not a single step at every edge) or an outline unlike the top's shape (kNotAQuad).
bool refuse_unclean_outline(const ShadedSegmentation& seg, const ShadedFaceSegmenter& segmenter,
                            const ShadingOptions& opt, const std::array<Vec2, 4>& quad,
                            const std::array<RefinedEdge, 4>& edges, CornerDetection& det) {
  if (refuse_unclean_edges(edges, opt, det)) return true;
  for (int k = 0; k < 4; ++k)
    if (longest_dark_run(seg, segmenter, opt, quad[k], quad[(k + 1) % 4]) > opt.max_dark_samples)
      return refuse(det, FaceStatus::kOccluded, "dark occluder next to an edge");
  for (const RefinedEdge& e : edges)
    if (e.side_k == 0 && std::abs(e.asymmetry) > opt.max_edge_asymmetry)
      return refuse(det, FaceStatus::kNotAQuad, "side face as bright as the top");
  if (unlike_top_aspect(quad, opt))
    return refuse(det, FaceStatus::kNotAQuad, "outline unlike the top face's shape");
  return false;
}

double edge_residual(const RefinedEdge& e) { return e.fit.rms_px; }

// An edge's share in its corners' confidence: falls with the normalised residual above 1 and with < 10
// support points.
double edge_quality(const RefinedEdge& e) {
  const double excess = std::max(0.0, e.chi - 1.0);
  return std::min(1.0, e.fit.points / 10.0) / (1.0 + excess * excess);
}

}  // namespace

ShadedCornerDetector::ShadedCornerDetector(const CornerDetectorOptions& options)
    : options_(options),
      segmenter_(options.shading, options.min_area_px, options.second_blob_fraction,
                 options.min_hole_fraction, options.min_hole_px),
      refiner_(options.shading) {
  segmenter_.set_support_rgb(options.support_rgb);
}

CornerDetection ShadedCornerDetector::detect(const RgbImageView& image) {
  const ShadingOptions& opt = options_.shading;
  CornerDetection det = start_detection(image, mask_);
  // 1. silhouette and top face (refusals: nothing found, holes, split)
  const ShadedSegmentation& seg = segmenter_.segment(image);
  if (!take_segmentation(seg, seg.top, mask_, det)) return det;
  det.area_px = static_cast<int>(std::lround(seg.top_area_px));
  const std::vector<Vec2> hull = clockwise_hull(seg.top_contour);
  det.outline = hull;

  // 2. the border: a top face touching it may continue outside (the mask lies up to ~2 px inside the
  //    face's outline under blur, hence the wider margin)
  if (refuse_cut_by_border(seg.top_contour, image, options_.border_margin_px + kMaskInsetPx, det)) return det;
  // 3. initial quadrilateral from the hull
  std::vector<Vec2> q0;
  if (!initial_quad(hull, opt.corner_exclusion_px, q0, det)) return det;
  const std::array<Vec2, 4> initial{q0[0], q0[1], q0[2], q0[3]};

  // 4. sub-pixel edges from grey levels (kGaps: an edge lost its step)
  std::array<Vec2, 4> quad = initial;
  std::array<RefinedEdge, 4> edges;
  std::string_view why;
  if (!refiner_.refine(seg, quad, edges, why))
    return refused(std::move(det),
                   why == GreyEdgeRefiner::kGaps ? FaceStatus::kOccluded : FaceStatus::kNotAQuad, why);
  if (geometry::signed_area(std::vector<Vec2>(quad.begin(), quad.end())) <= 0)
    return refused(std::move(det), FaceStatus::kNotAQuad, "refined quad not clockwise");
  if (ran_away(initial, quad, opt.search_half_width_px))
    return refused(std::move(det), FaceStatus::kNotAQuad, "refined corner far from the outline");
  if (refuse_corner_outside(quad, image, det)) return det;

  // 5. is the outline a clean quad, and the top face's?
  if (refuse_unclean_outline(seg, segmenter_, opt, quad, edges, det)) return det;
  // 6. order: clockwise on screen from the top-left sector's corner (the canonical order); confidence from
  //    the two edges at each corner
  report_corners(quad, per_edge(edges, edge_quality), per_edge(edges, edge_residual), det);
  return det;
}

}  // namespace vsgrasp::perception
