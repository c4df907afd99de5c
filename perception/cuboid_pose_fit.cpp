#include "perception/cuboid_pose_fit.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace vsgrasp::perception {
namespace {

using geometry::Vec2;
using Params = Eigen::Vector4d;

CuboidPose to_pose(const Params& p) { return CuboidPose{p(0), p(1), p(2), p(3)}; }
Params to_params(const CuboidPose& q) { return Params(q.x_m, q.y_m, q.height_m, q.yaw_rad); }

double huber(double z, double k) {
  const double a = std::abs(z);
  return a <= k ? 0.5 * z * z : k * (a - 0.5 * k);
}

// Residuals of all points for pose p; false when the outline cannot be projected.
bool residuals(const CuboidView& view, const Params& p, std::span<const Vec2> pts, std::vector<Vec2>& hull,
               std::vector<double>& r) {
  if (!(p(2) > 0) || !view.silhouette(to_pose(p), hull)) return false;
  outline_residuals(hull, pts, r);
  return true;
}

}  // namespace

void outline_residuals(const std::vector<Vec2>& hull, std::span<const Vec2> pts, std::vector<double>& r,
                       std::vector<int>* edge) {
  const std::size_t n = hull.size();
  Vec2 centre = Vec2::Zero();
  for (const Vec2& h : hull) centre += h;
  centre /= static_cast<double>(n);
  // per edge: start, unit direction, length, outward normal
  struct Seg {
    Vec2 a, d, nrm;
    double len;
  };
  std::vector<Seg> segs(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = hull[i], b = hull[(i + 1) % n];
    const double len = (b - a).norm();
    const Vec2 d = len > 0 ? Vec2((b - a) / len) : Vec2(1, 0);
    Vec2 nrm(d.y(), -d.x());
    if (nrm.dot(centre - a) > 0) nrm = -nrm;
    segs[i] = Seg{a, d, nrm, len};
  }
  r.resize(pts.size());
  if (edge) edge->resize(pts.size());
  for (std::size_t j = 0; j < pts.size(); ++j) {
    double best = std::numeric_limits<double>::infinity(), signed_best = 0;
    int best_edge = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 v = pts[j] - segs[i].a;
      const double t = std::clamp(v.dot(segs[i].d), 0.0, segs[i].len);
      const double dist = (v - t * segs[i].d).squaredNorm();
      if (dist < best) {
        best = dist;
        signed_best = v.dot(segs[i].nrm);
        best_edge = static_cast<int>(i);
      }
    }
    r[j] = signed_best;
    if (edge) (*edge)[j] = best_edge;
  }
}

CuboidFit fit_cuboid_pose(const CuboidView& view, std::span<const Vec2> pts, std::span<const double> sigma,
                          const CuboidPose& start, const CuboidFitSettings& settings) {
  const std::size_t m = pts.size();
  const auto sig = [&](std::size_t j) { return sigma.empty() ? 1.0 : sigma[j]; };
  CuboidFit fit;
  fit.pose = start;
  Params p = to_params(start);
  std::vector<Vec2> hull;
  std::vector<double> r, rp;
  if (m < 6 || !residuals(view, p, pts, hull, r)) return fit;
  const auto cost_of = [&](const std::vector<double>& res) {
    double c = 0;
    for (std::size_t j = 0; j < m; ++j) c += huber(res[j] / sig(j), settings.huber_k);
    return c;
  };
  double cost = cost_of(r), mu = 1e-3;
  const Params step(1e-6, 1e-6, 1e-6, 1e-6);
  Eigen::Matrix<double, Eigen::Dynamic, 4> jac(m, 4);
  for (int it = 0; it < settings.max_iterations; ++it) {
    fit.iterations = it + 1;
    for (int k = 0; k < 4; ++k) {
      Params q = p;
      q(k) += step(k);
      if (!residuals(view, q, pts, hull, rp)) return fit;
      for (std::size_t j = 0; j < m; ++j) jac(static_cast<Eigen::Index>(j), k) = (rp[j] - r[j]) / step(k);
    }
    // IRLS: Huber weights from the current residuals
    Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
    Eigen::Vector4d g = Eigen::Vector4d::Zero();
    for (std::size_t j = 0; j < m; ++j) {
      const double s = sig(j), z = std::abs(r[j]) / s;
      const double w = (z <= settings.huber_k ? 1.0 : settings.huber_k / z) / (s * s);
      const Eigen::RowVector4d row = jac.row(static_cast<Eigen::Index>(j));
      a.noalias() += w * row.transpose() * row;
      g.noalias() += w * row.transpose() * r[j];
    }
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::Matrix4d damped = a;
      damped.diagonal() += mu * a.diagonal().cwiseMax(1e-12);
      const Params delta = damped.ldlt().solve(-g);
      const Params q = p + delta;
      if (!delta.allFinite() || !residuals(view, q, pts, hull, rp)) {
        mu *= 10;
        continue;
      }
      const double c = cost_of(rp);
      if (c < cost) {
        // converged: the step moves the box by < 1 µm and turns it by < 10 µrad (≪ 0.01 px here)
        const bool converged =
            (cost - c) < 1e-9 * (1 + cost) ||
            (delta.head<3>().norm() < settings.converged_m && std::abs(delta(3)) < settings.converged_rad);
        p = q;
        r.swap(rp);
        cost = c;
        mu = std::max(1e-7, mu * 0.3);
        improved = true;
        if (converged) it = settings.max_iterations;
      } else {
        mu *= 10;
      }
    }
    if (!improved) break;
  }
  fit.pose = to_pose(p);
  fit.cost = cost;
  double sq = 0;
  for (std::size_t j = 0; j < m; ++j)
    if (std::abs(r[j]) <= settings.huber_k * sig(j)) {
      sq += r[j] * r[j];
      ++fit.inliers;
    }
  fit.rms_px = fit.inliers ? std::sqrt(sq / fit.inliers) : 0.0;
  fit.ok = true;
  return fit;
}

}  // namespace vsgrasp::perception
