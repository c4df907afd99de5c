#include "perception/corner_detector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

#include "perception/blob_ranking.h"
#include "perception/face_geometry.h"
#include "perception/whitened_chromaticity.h"

namespace vsgrasp::perception {
namespace {

using geometry::EdgeFit;
using geometry::fit_line;
using geometry::intersect;
using geometry::max_area_quad;
using geometry::signed_area;
using Vec2 = Eigen::Vector2d;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

std::string_view to_string(FaceStatus status) {
  switch (status) {
    case FaceStatus::kFound:
      return "found";
    case FaceStatus::kNotFound:
      return "not_found";
    case FaceStatus::kCutByBorder:
      return "cut_by_border";
    case FaceStatus::kOccluded:
      return "occluded";
    case FaceStatus::kNotAQuad:
      return "not_a_quad";
  }
  return "unknown";
}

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
  const int w = image.width, h = image.height;
  CornerDetection det;
  for (auto& p : det.px) p = Vec2(kNaN, kNaN);

  // 1. colour segmentation through the lookup table: a coarse pass over every kCoarse-th row and column
  //    finds the region of face pixels, the full-resolution mask is computed only there (plus a margin).
  //    A blob that no coarse sample hits is narrower than kCoarse pixels: too small to be a face.
  constexpr int kCoarse = 3;
  const auto face = [&](const std::uint8_t* px) {
    return lut_[((px[0] >> 3) << 10) | ((px[1] >> 3) << 5) | (px[2] >> 3)];
  };
  int v_min = h, v_max = -1, u_min = w, u_max = -1;
  for (int v = 0; v < h; v += kCoarse) {
    const std::uint8_t* row = image.pixel(0, v);
    for (int u = 0; u < w; u += kCoarse)
      if (face(row + 3 * u)) {
        v_min = std::min(v_min, v);
        v_max = v;
        u_min = std::min(u_min, u);
        u_max = std::max(u_max, u);
      }
  }
  mask_.create(h, w, CV_8U);
  mask_.setTo(0);
  if (v_max >= 0) {
    const int pad = kCoarse + options_.search_half_width_px + 2;
    u_min = std::max(0, u_min - pad);
    v_min = std::max(0, v_min - pad);
    u_max = std::min(w - 1, u_max + pad);
    v_max = std::min(h - 1, v_max + pad);
    for (int v = v_min; v <= v_max; ++v) {
      const std::uint8_t* src = image.pixel(u_min, v);
      std::uint8_t* dst = mask_.ptr<std::uint8_t>(v);
      for (int u = u_min; u <= u_max; ++u, src += 3) dst[u] = face(src);
    }
  }
  det.reason = "no pixel of the face colour";
  if (v_max < 0) return det;  // kNotFound

  // 2. blobs in the region of interest; the largest outer contour is the face
  const cv::Rect roi(u_min, v_min, u_max - u_min + 1, v_max - v_min + 1);
  Contours contours;
  std::vector<cv::Vec4i> hierarchy;
  cv::findContours(mask_(roi), contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_SIMPLE,
                   cv::Point(u_min, v_min));
  const BlobRanking blobs = rank_outer_contours(contours, hierarchy);
  const int best = blobs.largest;
  const double best_area = blobs.largest_area;
  det.reason = "largest face-coloured blob below min_area_px";
  if (best < 0 || best_area < options_.min_area_px) return det;  // kNotFound
  det.area_px = static_cast<int>(std::lround(best_area));
  std::vector<cv::Point> hull_i;
  cv::convexHull(contours[best], hull_i);
  std::vector<Vec2> hull;
  for (const cv::Point& p : hull_i) hull.emplace_back(p.x, p.y);
  if (signed_area(hull) < 0) std::reverse(hull.begin(), hull.end());  // clockwise on screen
  det.outline = hull;

  // 3. the border: a face touching it may continue outside
  const cv::Rect box = cv::boundingRect(contours[best]);
  const int m = options_.border_margin_px;
  if (box.x < m || box.y < m || box.x + box.width > w - m || box.y + box.height > h - m) {
    det.status = FaceStatus::kCutByBorder;
    det.reason = "blob touches the image border";
    return det;
  }
  // 4. holes (something in front of the face's middle) or a second piece (the face split by a finger)
  det.status = FaceStatus::kOccluded;
  det.reason = "hole in the face blob";
  const double hole_limit = std::max<double>(options_.min_hole_px, options_.min_hole_fraction * best_area);
  if (has_hole_over(contours, hierarchy, best, hole_limit)) return det;
  det.reason = "face split into several blobs";
  if (blobs.split(options_.second_blob_fraction, 4)) return det;

  // 5. initial quadrilateral from the hull
  det.status = FaceStatus::kNotAQuad;
  det.reason = "hull has fewer than 4 vertices";
  if (hull.size() < 4) return det;
  std::vector<Vec2> quad = max_area_quad(hull);
  const double min_edge = 2.0 * options_.corner_exclusion_px + 4.0;
  det.reason = "quad edge too short";
  for (int k = 0; k < 4; ++k)
    if ((quad[(k + 1) % 4] - quad[k]).norm() < min_edge) return det;

  // 6. sub-pixel edges: inside/outside transitions across each edge, midway between pixel centres;
  //    total-least-squares lines; adjacent lines intersect at the corners. Twice, the second time
  //    searching around the refined lines.
  std::array<EdgeFit, 4> fits;
  std::vector<Vec2> pts;
  const int hw = options_.search_half_width_px;
  const std::uint8_t* mdata = mask_.ptr<std::uint8_t>(0);
  const auto inside = [&](int u, int v) { return mdata[static_cast<std::size_t>(v) * w + u] != 0; };
  for (int iter = 0; iter < 2; ++iter) {
    for (int k = 0; k < 4; ++k) {
      const Vec2 a = quad[k], b = quad[(k + 1) % 4];
      const double len = (b - a).norm();
      const Vec2 d = (b - a) / len;
      const Vec2 n(d.y(), -d.x());  // outward for a clockwise-on-screen polygon
      const bool horizontal = std::abs(d.x()) >= std::abs(d.y());
      pts.clear();
      int missing = 0;
      // walk the edge one pixel at a time along its major axis
      const double a_major = horizontal ? a.x() : a.y(), d_major = horizontal ? d.x() : d.y();
      const double t_lo = options_.corner_exclusion_px, t_hi = len - options_.corner_exclusion_px;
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
      fits[k].dir = d;
      fits[k].missing = missing;
      det.reason = "fewer than 3 edge points";
      if (pts.size() < 3) return det;  // kNotAQuad
      fit_line(pts, fits[k]);
    }
    for (int k = 0; k < 4; ++k)
      if (!intersect(fits[(k + 3) % 4], fits[k], quad[k])) {  // corner k = edges k−1 and k
        det.reason = "parallel adjacent edges";
        return det;
      }
  }
  det.reason = "refined quad not clockwise";
  if (signed_area(quad) <= 0) return det;
  for (int k = 0; k < 4; ++k) det.edge_rms_px[k] = fits[k].rms_px;

  // 7. is the outline a clean quad? Edge residuals, gaps, and dark occluder pixels just outside the edges.
  const auto looks_grey = [&](const std::uint8_t* px) {
    if (!(options_.occluder_grey_tolerance > 0)) return true;
    const double s = px[0] + px[1] + px[2];
    if (s < 3) return true;  // black: no chromaticity to judge
    return (Eigen::Vector3d(px[0], px[1], px[2]) / s - Eigen::Vector3d::Constant(1.0 / 3.0)).norm() <=
           options_.occluder_grey_tolerance;
  };
  det.status = FaceStatus::kOccluded;
  for (int k = 0; k < 4; ++k) {
    const EdgeFit& f = fits[k];
    if (f.rms_px > options_.max_edge_rms_px || f.max_dev_px > options_.max_edge_dev_px ||
        f.missing > options_.max_missing_fraction * (f.points + f.missing)) {
      det.reason =
          f.missing > options_.max_missing_fraction * (f.points + f.missing) ? "edge gaps" : "edge residual";
      return det;
    }
    const Vec2 a = quad[k], b = quad[(k + 1) % 4];
    const double len = (b - a).norm();
    const Vec2 d = (b - a) / len, n(d.y(), -d.x());
    int dark = 0;
    for (double t = 0.0; t <= len; t += 2.0) {
      const Vec2 p = a + t * d + options_.occluder_probe_px * n;
      const int u = static_cast<int>(std::lround(p.x())), v = static_cast<int>(std::lround(p.y()));
      if (u < 0 || v < 0 || u >= w || v >= h) continue;
      const std::uint8_t* px = image.pixel(u, v);
      if (std::max({px[0], px[1], px[2]}) <= options_.occluder_max_value && looks_grey(px)) ++dark;
    }
    if (dark > options_.max_dark_samples) {
      det.reason = "dark occluder next to an edge";
      return det;
    }
  }
  for (int k = 0; k < 4; ++k)
    if (quad[k].x() < 0 || quad[k].y() < 0 || quad[k].x() > w - 1 || quad[k].y() > h - 1) {
      det.status = FaceStatus::kCutByBorder;
      det.reason = "a corner lies outside the image";
      return det;
    }

  // 8. order: clockwise on screen from the top-left sector's corner (the canonical order); confidence from
  // the two edges at each corner
  const int first = geometry::first_corner(quad.data());
  const auto edge_quality = [&](const EdgeFit& f) {
    const double excess = std::max(0.0, f.rms_px - 0.3) / 0.2;
    return std::min(1.0, f.points / 10.0) / (1.0 + excess * excess);
  };
  std::array<double, 4> rms_sorted{};
  for (int k = 0; k < 4; ++k) {
    const int src = (first + k) % 4;
    det.px[k] = quad[src];
    det.visible[k] = true;
    det.confidence[k] = std::min(edge_quality(fits[(src + 3) % 4]), edge_quality(fits[src]));
    rms_sorted[k] = fits[src].rms_px;
  }
  det.edge_rms_px = rms_sorted;
  det.complete = true;
  det.status = FaceStatus::kFound;
  det.reason = {};
  return det;
}

}  // namespace vsgrasp::perception
