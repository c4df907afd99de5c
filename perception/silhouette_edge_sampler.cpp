#include "perception/silhouette_edge_sampler.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace vsgrasp::perception {
namespace {

using geometry::Vec2;
constexpr double kStep = 0.5;        // sample spacing across the edge [px]
constexpr double kLocalReach = 2.5;  // the refinement's colours lie this far either side of the crossing [px]
constexpr int kColourReach = 9;      // samples either side of the mask's step whose colours are read

// Bilinear colour of the smoothed roi at roi pixel (x, y); false outside it.
bool colour_at(const cv::Mat& img, double x, double y, Eigen::Vector3f& out) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= img.cols || y0 + 1 >= img.rows) return false;
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* r0 = img.ptr<float>(y0) + 3 * x0;
  const float* r1 = img.ptr<float>(y0 + 1) + 3 * x0;
  for (int c = 0; c < 3; ++c)
    out[c] = (1 - fy) * ((1 - fx) * r0[c] + fx * r0[3 + c]) + fy * ((1 - fx) * r1[c] + fx * r1[3 + c]);
  return true;
}

// The profile's colour at fractional sample index x (linear between samples).
Eigen::Vector3f colour_along(const std::vector<Eigen::Vector3f>& col, double x) {
  const int k = std::clamp(static_cast<int>(std::floor(x)), 0, static_cast<int>(col.size()) - 2);
  const float f = static_cast<float>(x - k);
  return (1 - f) * col[static_cast<std::size_t>(k)] + f * col[static_cast<std::size_t>(k + 1)];
}

// Both ends of the profile inside the roi (with the bilinear neighbour), so every sample between is.
bool profile_in_roi(const cv::Mat& smoothed, const Vec2& q, const Vec2& nrm, double half_width_px) {
  const Vec2 p_in = q - half_width_px * nrm, p_out = q + half_width_px * nrm;
  const auto in_roi = [&](const Vec2& p) {
    return p.x() >= 0 && p.y() >= 0 && p.x() < smoothed.cols - 1 && p.y() < smoothed.rows - 1;
  };
  return in_roi(p_in) && in_roi(p_out);
}

// The silhouette mask's inside → outside step nearest the predicted edge (the profile's middle): the
// sample index before it, −1 when there is none. It lies within a pixel of the edge (the mask's
// chromaticity test is blind to shade, so the cube's shadow beside it stays outside).
int mask_step(const cv::Mat& silhouette, const Vec2& q, const Vec2& nrm, double half_width_px, int samples) {
  int best = -1;
  bool was_in = false;
  for (int k = 0; k < samples; ++k) {
    const Vec2 p = q + (-half_width_px + k * kStep) * nrm;
    const bool in =
        silhouette.at<std::uint8_t>(static_cast<int>(p.y() + 0.5), static_cast<int>(p.x() + 0.5)) != 0;
    if (k > 0 && was_in && !in && (best < 0 || std::abs(k - samples / 2) < std::abs(best - samples / 2)))
      best = k - 1;
    was_in = in;
  }
  return best;
}

// The sub-pixel step: the ½ crossing between the colours kLocalReach either side of the current estimate
// x (a symmetric blur leaves it on the edge, whatever lies a few pixels on: the cube's shadow, a thin dark
// side face, a highlight), twice, within the samples [c_lo, c_hi] whose colours were read. x in samples;
// a0, a1: the crossing's neighbours' share of the inside colour; contrast: the colour distance across.
struct Crossing {
  double x = 0, a0 = 1, a1 = 0, contrast = 0;
};

bool colour_crossing(const std::vector<Eigen::Vector3f>& col, int c_lo, int c_hi, double contrast_floor,
                     Crossing& c) {
  bool kept = false;
  for (int it = 0; it < 2; ++it) {
    const double lo = c.x - kLocalReach / kStep, hi = c.x + kLocalReach / kStep;
    kept = false;
    if (lo < c_lo || hi > c_hi) break;
    const Eigen::Vector3f in = colour_along(col, lo), out_c = colour_along(col, hi);
    const Eigen::Vector3f axis = in - out_c;
    const float norm_sq = axis.squaredNorm();
    c.contrast = std::sqrt(norm_sq);
    if (!(c.contrast >= contrast_floor)) break;
    int k_best = -1;
    double best_x = 0;
    for (int k = static_cast<int>(std::floor(lo)); k < static_cast<int>(std::ceil(hi)); ++k) {
      const double p0 = (col[static_cast<std::size_t>(k)] - out_c).dot(axis) / norm_sq;
      const double p1 = (col[static_cast<std::size_t>(k + 1)] - out_c).dot(axis) / norm_sq;
      if (!(p0 >= 0.5 && p1 < 0.5)) continue;
      const double cx = k + (p0 - 0.5) / (p0 - p1);
      if (k_best < 0 || std::abs(cx - c.x) < std::abs(best_x - c.x)) {
        k_best = k;
        best_x = cx;
        c.a0 = p0;
        c.a1 = p1;
      }
    }
    kept = k_best >= 0;
    if (!kept) break;
    c.x = best_x;
  }
  return kept;
}

// One profile's boundary point across the edge through q (roi pixels, outward normal nrm): its offset
// from q along nrm [px] and its expected error (noise / contrast / slope). Empty when the profile leaves
// the roi, the mask has no step or the colours no crossing. col: scratch, one colour per sample.
struct ProfilePoint {
  double offset_px = 0, sigma_px = 0;
};

std::optional<ProfilePoint> profile_point(const ShadedSegmentation& seg, const SilhouetteSamplerSettings& s,
                                          const Vec2& q, const Vec2& nrm, double contrast_floor,
                                          std::vector<Eigen::Vector3f>& col) {
  const int samples = static_cast<int>(col.size());
  if (!profile_in_roi(seg.smoothed, q, nrm, s.half_width_px)) return std::nullopt;
  const int best = mask_step(seg.silhouette, q, nrm, s.half_width_px, samples);
  if (best < 0) return std::nullopt;
  // colours only where the refinement looks: kColourReach either side of the step
  const int c_lo = std::max(0, best - kColourReach), c_hi = std::min(samples - 1, best + 1 + kColourReach);
  for (int k = c_lo; k <= c_hi; ++k) {
    const Vec2 p = q + (-s.half_width_px + k * kStep) * nrm;
    colour_at(seg.smoothed, p.x(), p.y(), col[static_cast<std::size_t>(k)]);
  }
  Crossing c;
  c.x = best + 0.5;  // in samples
  if (!colour_crossing(col, c_lo, c_hi, contrast_floor, c)) return std::nullopt;
  const double slope = std::max((c.a0 - c.a1) / kStep, 0.05);  // share per px
  return ProfilePoint{-s.half_width_px + c.x * kStep, seg.smoothed_noise_sigma / c.contrast / slope};
}

}  // namespace

void sample_silhouette_edges(const ShadedSegmentation& seg, const std::vector<Vec2>& hull,
                             const SilhouetteSamplerSettings& s, SilhouetteEdgePoints& out) {
  out.px.clear();
  out.sigma_px.clear();
  out.edge.clear();
  const std::size_t n = hull.size();
  out.profiles.assign(n, 0);
  out.missing.assign(n, 0);
  Vec2 centre = Vec2::Zero();
  for (const Vec2& h : hull) centre += h;
  centre /= static_cast<double>(n);
  const Vec2 origin(seg.roi.x, seg.roi.y);
  const int samples = 2 * static_cast<int>(std::lround(s.half_width_px / kStep)) + 1;
  std::vector<Eigen::Vector3f> col(static_cast<std::size_t>(samples));
  const double contrast_floor = std::max(s.min_contrast, 4.0 * seg.smoothed_noise_sigma);
  for (std::size_t i = 0; i < n; ++i) {
    // the outline's edge i, one profile per pixel along it (vertex_exclusion_px from its ends left out)
    const Vec2 a = hull[i], b = hull[(i + 1) % n];
    const double len = (b - a).norm();
    if (len < 2 * s.vertex_exclusion_px + 1) continue;
    const Vec2 d = (b - a) / len;
    Vec2 nrm(d.y(), -d.x());
    if (nrm.dot(centre - a) > 0) nrm = -nrm;  // outward
    for (double t = s.vertex_exclusion_px; t <= len - s.vertex_exclusion_px; t += 1.0) {
      ++out.profiles[i];
      const Vec2 q = a + t * d - origin;
      const std::optional<ProfilePoint> point = profile_point(seg, s, q, nrm, contrast_floor, col);
      if (!point) {
        ++out.missing[i];
        continue;
      }
      out.px.push_back(q + origin + point->offset_px * nrm);
      out.sigma_px.push_back(point->sigma_px);
      out.edge.push_back(static_cast<int>(i));
    }
  }
}

}  // namespace vsgrasp::perception
