#include "perception/corner_detector.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "perception/blob_ranking.h"
#include "perception/detector_steps.h"
#include "perception/polygon_geometry.h"
#include "perception/support_check.h"
#include "perception/whitened_chromaticity.h"

namespace vsgrasp::perception {
namespace {

using geometry::EdgeFit;
using geometry::fit_line;
using geometry::intersect;
using geometry::signed_area;
using Vec2 = Eigen::Vector2d;

// The face class of one RGB pixel from the 32×32×32 lookup table (255 = face).
std::uint8_t face_class(const std::vector<std::uint8_t>& lut, const std::uint8_t* px) {
  return lut[((px[0] >> 3) << 10) | ((px[1] >> 3) << 5) | (px[2] >> 3)];
}

// Colour segmentation through the lookup table: a coarse pass over every kCoarse-th row and column finds
// the region of face pixels, the full-resolution mask (cleared, image-sized) is computed only there (plus
// a margin). A blob that no coarse sample hits is narrower than kCoarse pixels: too small to be a face.
// Returns that region, or nothing when no coarse sample is face-coloured.
std::optional<cv::Rect> face_colour_mask(const RgbImageView& image, const std::vector<std::uint8_t>& lut,
                                         int search_half_width_px, cv::Mat& mask) {
  const int w = image.width, h = image.height;
  constexpr int kCoarse = 3;
  int v_min = h, v_max = -1, u_min = w, u_max = -1;
  for (int v = 0; v < h; v += kCoarse) {
    const std::uint8_t* row = image.pixel(0, v);
    for (int u = 0; u < w; u += kCoarse)
      if (face_class(lut, row + 3 * u)) {
        v_min = std::min(v_min, v);
        v_max = v;
        u_min = std::min(u_min, u);
        u_max = std::max(u_max, u);
      }
  }
  if (v_max < 0) return std::nullopt;
  const int pad = kCoarse + search_half_width_px + 2;
  u_min = std::max(0, u_min - pad);
  v_min = std::max(0, v_min - pad);
  u_max = std::min(w - 1, u_max + pad);
  v_max = std::min(h - 1, v_max + pad);
  for (int v = v_min; v <= v_max; ++v) {
    const std::uint8_t* src = image.pixel(u_min, v);
    std::uint8_t* dst = mask.ptr<std::uint8_t>(v);
    for (int u = u_min; u <= u_max; ++u, src += 3) dst[u] = face_class(lut, src);
  }
  return cv::Rect(u_min, v_min, u_max - u_min + 1, v_max - v_min + 1);
}

// Refuses (kOccluded) a face blob with a hole (something in front of its middle) or a second piece of
// comparable size (the face split by a finger).
bool refuse_holes_or_split(const Contours& contours, const std::vector<cv::Vec4i>& hierarchy,
                           const BlobRanking& blobs, const CornerDetectorOptions& options,
                           CornerDetection& det) {
  const double hole_limit =
      std::max<double>(options.min_hole_px, options.min_hole_fraction * blobs.largest_area);
  if (has_hole_over(contours, hierarchy, blobs.largest, hole_limit))
    return refuse(det, FaceStatus::kOccluded, "hole in the face blob");
  if (blobs.split(options.second_blob_fraction, 4))
    return refuse(det, FaceStatus::kOccluded, "face split into several blobs");
  return false;
}

// One edge a → b of a clockwise-on-screen quad: the mask's inside/outside transitions across it, midway
// between pixel centres, walking the edge one pixel at a time along its major axis (the corners'
// corner_exclusion_px left out) and searching ±search_half_width_px across it. Sets fit.dir and
// fit.missing (profiles without a transition); the points into pts.
void sample_mask_edge(const cv::Mat& mask, const CornerDetectorOptions& options, const Vec2& a, const Vec2& b,
                      EdgeFit& fit, std::vector<Vec2>& pts) {
  const int w = mask.cols, h = mask.rows;
  const int hw = options.search_half_width_px;
  const std::uint8_t* mdata = mask.ptr<std::uint8_t>(0);
  const auto inside = [&](int u, int v) { return mdata[static_cast<std::size_t>(v) * w + u] != 0; };
  const double len = (b - a).norm();
  const Vec2 d = (b - a) / len;
  const Vec2 n(d.y(), -d.x());  // outward for a clockwise-on-screen polygon
  const bool horizontal = std::abs(d.x()) >= std::abs(d.y());
  pts.clear();
  int missing = 0;
  const double a_major = horizontal ? a.x() : a.y(), d_major = horizontal ? d.x() : d.y();
  const double t_lo = options.corner_exclusion_px, t_hi = len - options.corner_exclusion_px;
  const double m0 = a_major + d_major * t_lo, m1 = a_major + d_major * t_hi;
  const int i0 = static_cast<int>(std::ceil(std::min(m0, m1))),
            i1 = static_cast<int>(std::floor(std::max(m0, m1)));
  const int s = (horizontal ? n.y() : n.x()) > 0 ? 1 : -1;  // outward step along the minor axis
  for (int i = i0; i <= i1; ++i) {
    const double t = (i - a_major) / d_major;
    const double minor0 = horizontal ? a.y() + t * d.y() : a.x() + t * d.x();
    const int c0 = static_cast<int>(std::lround(minor0));
    double best_minor = 0, best_dist = 1e9;
    for (int j = c0 - hw; j <= c0 + hw; ++j) {
      const int jn = j + s;
      const int lim = horizontal ? h : w;
      if (j < 0 || jn < 0 || j >= lim || jn >= lim) continue;
      const bool in_j = horizontal ? inside(i, j) : inside(j, i);
      const bool in_jn = horizontal ? inside(i, jn) : inside(jn, i);
      if (!in_j || in_jn) continue;
      const double mid = j + 0.5 * s;
      if (std::abs(mid - minor0) < best_dist) {
        best_dist = std::abs(mid - minor0);
        best_minor = mid;
      }
    }
    if (best_dist > hw + 1) {
      ++missing;
      continue;
    }
    pts.push_back(horizontal ? Vec2(i, best_minor) : Vec2(best_minor, i));
  }
  fit.dir = d;
  fit.missing = missing;
}

// Sub-pixel edges: sample_mask_edge's points, a total-least-squares line per edge, adjacent lines
// intersected at the corners; twice, the second time searching around the refined lines. Refuses
// (kNotAQuad) an edge with fewer than 3 points or parallel adjacent edges.
bool refine_quad(const cv::Mat& mask, const CornerDetectorOptions& options, std::vector<Vec2>& quad,
                 std::array<EdgeFit, 4>& fits, CornerDetection& det) {
  std::vector<Vec2> pts;
  for (int iter = 0; iter < 2; ++iter) {
    for (int k = 0; k < 4; ++k) {
      sample_mask_edge(mask, options, quad[k], quad[(k + 1) % 4], fits[k], pts);
      if (pts.size() < 3) {
        refuse(det, FaceStatus::kNotAQuad, "fewer than 3 edge points");
        return false;
      }
      fit_line(pts, fits[k]);
    }
    for (int k = 0; k < 4; ++k)
      if (!intersect(fits[(k + 3) % 4], fits[k], quad[k])) {  // corner k = edges k−1 and k
        refuse(det, FaceStatus::kNotAQuad, "parallel adjacent edges");
        return false;
      }
  }
  return true;
}

// A dark pixel that may be an occluder: grey enough (or black), unless the tolerance is off.
bool looks_grey(const std::uint8_t* px, double occluder_grey_tolerance) {
  if (!(occluder_grey_tolerance > 0)) return true;
  const double s = px[0] + px[1] + px[2];
  if (s < 3) return true;  // black: no chromaticity to judge
  return (Eigen::Vector3d(px[0], px[1], px[2]) / s - Eigen::Vector3d::Constant(1.0 / 3.0)).norm() <=
         occluder_grey_tolerance;
}

// Dark occluder-like pixels occluder_probe_px outside the edge a → b, one probe every 2 px along it.
int dark_samples_beside(const RgbImageView& image, const CornerDetectorOptions& options, const Vec2& a,
                        const Vec2& b) {
  const int w = image.width, h = image.height;
  const double len = (b - a).norm();
  const Vec2 d = (b - a) / len, n(d.y(), -d.x());
  int dark = 0;
  for (double t = 0.0; t <= len; t += 2.0) {
    const Vec2 p = a + t * d + options.occluder_probe_px * n;
    const int u = static_cast<int>(std::lround(p.x())), v = static_cast<int>(std::lround(p.y()));
    if (u < 0 || v < 0 || u >= w || v >= h) continue;
    const std::uint8_t* px = image.pixel(u, v);
    if (std::max({px[0], px[1], px[2]}) <= options.occluder_max_value &&
        looks_grey(px, options.occluder_grey_tolerance))
      ++dark;
  }
  return dark;
}

// Refuses (kOccluded) an outline that is not a clean quad: edge residuals or gaps, or dark occluder pixels
// just outside an edge (edge by edge).
bool refuse_unclean_edges(const RgbImageView& image, const std::vector<Vec2>& quad,
                          const std::array<EdgeFit, 4>& fits, const CornerDetectorOptions& options,
                          CornerDetection& det) {
  for (int k = 0; k < 4; ++k) {
    const EdgeFit& f = fits[k];
    const bool gaps = f.missing > options.max_missing_fraction * (f.points + f.missing);
    if (f.rms_px > options.max_edge_rms_px || f.max_dev_px > options.max_edge_dev_px || gaps)
      return refuse(det, FaceStatus::kOccluded, gaps ? "edge gaps" : "edge residual");
    if (dark_samples_beside(image, options, quad[k], quad[(k + 1) % 4]) > options.max_dark_samples)
      return refuse(det, FaceStatus::kOccluded, "dark occluder next to an edge");
  }
  return false;
}

double edge_residual(const EdgeFit& f) { return f.rms_px; }

// An edge's share in its corners' confidence: falls with the residual above 0.3 px and with < 10 points.
double edge_quality(const EdgeFit& f) {
  const double excess = std::max(0.0, f.rms_px - 0.3) / 0.2;
  return std::min(1.0, f.points / 10.0) / (1.0 + excess * excess);
}

}  // namespace

std::string_view to_string(FaceStatus status) { return to_name(kFaceStatusNames, status); }

CornerDetector::CornerDetector(const CornerDetectorOptions& options)
    : options_(options), lut_(32 * 32 * 32, 0) {
  const Eigen::Vector3f& f = options_.face_rgb;
  const float fs = f.sum();
  if (!(fs > 0.0f) || f.minCoeff() < 0.0f) {
    std::ostringstream msg;
    msg << "CornerDetector: face_rgb must be non-negative with a positive sum, got " << f.transpose();
    throw std::invalid_argument(msg.str());
  }
  if (!(options_.chroma_tolerance > 0) || !(options_.max_edge_rms_px > 0) ||
      !(options_.max_edge_dev_px > 0) || options_.search_half_width_px < 1 ||
      !(options_.max_whitening >= 0 && options_.max_whitening < 1))
    throw std::invalid_argument(
        "CornerDetector: chroma_tolerance, max_edge_rms_px, max_edge_dev_px must be > 0, "
        "search_half_width_px >= 1 and max_whitening in [0, 1)");
  const Eigen::Vector3d chroma = (f / fs).cast<double>();
  for (int r = 0; r < 32; ++r)
    for (int g = 0; g < 32; ++g)
      for (int b = 0; b < 32; ++b) {
        const Eigen::Vector3d c(r * 8 + 3.5, g * 8 + 3.5, b * 8 + 3.5);  // bin centre
        const double s = c.sum();
        const bool face =
            s >= options_.min_channel_sum &&
            distance_to_whitened(c / s, chroma, options_.max_whitening) <= options_.chroma_tolerance;
        lut_[(r << 10) | (g << 5) | b] = face ? 255 : 0;
      }
  if (options_.method == CornerMethod::kShading) shaded_.emplace(options_);
  if (options_.method == CornerMethod::kModel) model_.emplace(options_);
}

void CornerDetector::set_focus(const std::optional<BlobFocus>& focus) {
  focus_ = focus;
  if (shaded_) shaded_->set_focus(focus);
  if (model_) model_->set_focus(focus);
}

CornerDetection CornerDetector::detect(const RgbImageView& image, const Eigen::Vector3d& up_in_camera) {
  if (!model_) return detect(image);
  image.check();
  return model_->detect(image, up_in_camera);
}

CornerDetection CornerDetector::detect(const RgbImageView& image) {
  if (model_)
    throw std::invalid_argument("CornerDetector (kModel): detect() needs the camera's up direction");
  image.check();
  if (shaded_) return shaded_->detect(image);
  return detect_top_colour(image);
}

CornerDetection CornerDetector::detect_top_colour(const RgbImageView& image) {
  CornerDetection det = start_detection(image, mask_);
  // 1. colour segmentation: the face-coloured region and its mask
  const std::optional<cv::Rect> roi = face_colour_mask(image, lut_, options_.search_half_width_px, mask_);
  if (!roi) return refused(std::move(det), FaceStatus::kNotFound, "no pixel of the face colour");

  // 2. blobs in the region of interest; the largest outer contour is the face
  Contours contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask_(*roi), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE, roi->tl());
  OnSupport on_tray;
  if (options_.support_rgb.sum() > 0)
    on_tray = [&](const cv::Rect& r) { return on_support(image, r, options_.support_rgb); };
  const BlobRanking blobs = rank_outer_contours(contours, hierarchy, focus_, on_tray);
  if (blobs.none_on_support)
    return refused(std::move(det), FaceStatus::kNotFound, "face-coloured blobs, none on the tray");
  if (blobs.too_small(options_.min_area_px))
    return refused(std::move(det), FaceStatus::kNotFound, "largest face-coloured blob below min_area_px");
  const std::vector<cv::Point>& face = contours[blobs.largest];
  det.area_px = static_cast<int>(std::lround(blobs.largest_area));
  const std::vector<Vec2> hull = clockwise_hull(face);
  det.outline = hull;

  // 3. the border: a face touching it may continue outside
  if (refuse_cut_by_border(face, image, options_.border_margin_px, det)) return det;
  // 4. holes (something in front of the face's middle) or a second piece (the face split by a finger)
  if (refuse_holes_or_split(contours, hierarchy, blobs, options_, det)) return det;
  // 5. initial quadrilateral from the hull
  std::vector<Vec2> quad;
  if (!initial_quad(hull, options_.corner_exclusion_px, quad, det)) return det;
  // 6. sub-pixel edges from the mask, twice
  std::array<EdgeFit, 4> fits;
  if (!refine_quad(mask_, options_, quad, fits, det)) return det;
  if (signed_area(quad) <= 0)
    return refused(std::move(det), FaceStatus::kNotAQuad, "refined quad not clockwise");
  det.edge_rms_px = per_edge(fits, edge_residual);

  // 7. is the outline a clean quad? Edge residuals, gaps, and dark occluder pixels just outside the edges.
  if (refuse_unclean_edges(image, quad, fits, options_, det)) return det;
  if (refuse_corner_outside(quad, image, det)) return det;
  // 8. order: clockwise on screen from the top-left sector's corner (the canonical order); confidence from
  //    the two edges at each corner
  report_corners(quad, per_edge(fits, edge_quality), per_edge(fits, edge_residual), det);
  return det;
}

}  // namespace vsgrasp::perception
