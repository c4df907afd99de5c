#include "perception/silhouette_edge_sampler.h"

#include <algorithm>
#include <cmath>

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
    const Vec2 a = hull[i], b = hull[(i + 1) % n];
    const double len = (b - a).norm();
    if (len < 2 * s.vertex_exclusion_px + 1) continue;
    const Vec2 d = (b - a) / len;
    Vec2 nrm(d.y(), -d.x());
    if (nrm.dot(centre - a) > 0) nrm = -nrm;  // outward
    for (double t = s.vertex_exclusion_px; t <= len - s.vertex_exclusion_px; t += 1.0) {
      ++out.profiles[i];
      const Vec2 q = a + t * d - origin;
      // both ends inside the roi (with the bilinear neighbour), so every sample between is
      const Vec2 p_in = q - s.half_width_px * nrm, p_out = q + s.half_width_px * nrm;
      const auto in_roi = [&](const Vec2& p) {
        return p.x() >= 0 && p.y() >= 0 && p.x() < seg.smoothed.cols - 1 && p.y() < seg.smoothed.rows - 1;
      };
      if (!in_roi(p_in) || !in_roi(p_out)) {
        ++out.missing[i];
        continue;
      }
      // the silhouette mask's inside → outside step nearest the predicted edge: within a pixel of the edge
      // (its chromaticity test is blind to shade, so the cube's shadow beside it stays outside)
      int best = -1;
      bool was_in = false;
      for (int k = 0; k < samples; ++k) {
        const Vec2 p = q + (-s.half_width_px + k * kStep) * nrm;
        const bool in = seg.silhouette.at<std::uint8_t>(static_cast<int>(p.y() + 0.5),
                                                        static_cast<int>(p.x() + 0.5)) != 0;
        if (k > 0 && was_in && !in && (best < 0 || std::abs(k - samples / 2) < std::abs(best - samples / 2)))
          best = k - 1;
        was_in = in;
      }
      if (best < 0) {
        ++out.missing[i];
        continue;
      }
      double a0 = 1, a1 = 0, contrast = 0;
      double x = best + 0.5;  // in samples
      // colours only where the refinement looks: kColourReach either side of the step
      const int c_lo = std::max(0, best - kColourReach),
                c_hi = std::min(samples - 1, best + 1 + kColourReach);
      for (int k = c_lo; k <= c_hi; ++k) {
        const Vec2 p = q + (-s.half_width_px + k * kStep) * nrm;
        colour_at(seg.smoothed, p.x(), p.y(), col[static_cast<std::size_t>(k)]);
      }
      // sub-pixel: the ½ crossing between the colours kLocalReach either side of the current estimate
      // (a symmetric blur leaves it on the edge, whatever lies a few pixels on: the cube's shadow, a thin
      // dark side face, a highlight), twice
      bool kept = false;
      for (int it = 0; it < 2; ++it) {
        const double lo = x - kLocalReach / kStep, hi = x + kLocalReach / kStep;
        kept = false;
        if (lo < c_lo || hi > c_hi) break;
        const Eigen::Vector3f in = colour_along(col, lo), out_c = colour_along(col, hi);
        const Eigen::Vector3f axis = in - out_c;
        const float norm_sq = axis.squaredNorm();
        contrast = std::sqrt(norm_sq);
        if (!(contrast >= contrast_floor)) break;
        int k_best = -1;
        double best_x = 0;
        for (int k = static_cast<int>(std::floor(lo)); k < static_cast<int>(std::ceil(hi)); ++k) {
          const double p0 = (col[static_cast<std::size_t>(k)] - out_c).dot(axis) / norm_sq;
          const double p1 = (col[static_cast<std::size_t>(k + 1)] - out_c).dot(axis) / norm_sq;
          if (!(p0 >= 0.5 && p1 < 0.5)) continue;
          const double cx = k + (p0 - 0.5) / (p0 - p1);
          if (k_best < 0 || std::abs(cx - x) < std::abs(best_x - x)) {
            k_best = k;
            best_x = cx;
            a0 = p0;
            a1 = p1;
          }
        }
        kept = k_best >= 0;
        if (!kept) break;
        x = best_x;
      }
      if (!kept) {
        ++out.missing[i];
        continue;
      }
      const double offset = -s.half_width_px + x * kStep;
      const double slope = std::max((a0 - a1) / kStep, 0.05);  // share per px
      out.px.push_back(q + origin + offset * nrm);
      out.sigma_px.push_back(seg.smoothed_noise_sigma / contrast / slope);
      out.edge.push_back(static_cast<int>(i));
    }
  }
}

}  // namespace vsgrasp::perception
