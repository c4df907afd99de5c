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

namespace {

// The robust least-squares problem: the points' signed distances from the projected outline, each over
// its σ, under the Huber loss.
struct OutlineProblem {
  const CuboidView& view;
  std::span<const Vec2> pts;
  std::span<const double> sigma;
  const CuboidFitSettings& settings;
  std::vector<Vec2> hull;  // scratch: the last projected outline

  double sig(std::size_t j) const { return sigma.empty() ? 1.0 : sigma[j]; }
  bool residuals_at(const Params& p, std::vector<double>& r) { return residuals(view, p, pts, hull, r); }
  double cost_of(const std::vector<double>& res) const {
    double c = 0;
    for (std::size_t j = 0; j < pts.size(); ++j) c += huber(res[j] / sig(j), settings.huber_k);
    return c;
  }
};

// Levenberg–Marquardt's iterate: the pose, its residuals (and a scratch for a trial's), cost, damping.
struct FitState {
  Params p;
  std::vector<double> r, rp;
  double cost = 0, mu = 1e-3;
};

// Forward differences of the residuals at s.p; false when a perturbed outline cannot be projected.
bool jacobian(OutlineProblem& prob, FitState& s, Eigen::Matrix<double, Eigen::Dynamic, 4>& jac) {
  const Params step(1e-6, 1e-6, 1e-6, 1e-6);
  for (int k = 0; k < 4; ++k) {
    Params q = s.p;
    q(k) += step(k);
    if (!prob.residuals_at(q, s.rp)) return false;
    for (std::size_t j = 0; j < prob.pts.size(); ++j)
      jac(static_cast<Eigen::Index>(j), k) = (s.rp[j] - s.r[j]) / step(k);
  }
  return true;
}

// IRLS: the normal equations a·δ = −g with Huber weights from the current residuals.
void normal_equations(const OutlineProblem& prob, const Eigen::Matrix<double, Eigen::Dynamic, 4>& jac,
                      const std::vector<double>& r, Eigen::Matrix4d& a, Eigen::Vector4d& g) {
  a = Eigen::Matrix4d::Zero();
  g = Eigen::Vector4d::Zero();
  for (std::size_t j = 0; j < prob.pts.size(); ++j) {
    const double s = prob.sig(j), z = std::abs(r[j]) / s;
    const double w = (z <= prob.settings.huber_k ? 1.0 : prob.settings.huber_k / z) / (s * s);
    const Eigen::RowVector4d row = jac.row(static_cast<Eigen::Index>(j));
    a.noalias() += w * row.transpose() * row;
    g.noalias() += w * row.transpose() * r[j];
  }
}

// Up to 8 damped steps, raising the damping until one lowers the cost; takes that one. False when none
// did; `converged` when the one taken changed the cost or the pose by next to nothing.
bool damped_step(OutlineProblem& prob, const Eigen::Matrix4d& a, const Eigen::Vector4d& g, FitState& s,
                 bool& converged) {
  for (int tries = 0; tries < 8; ++tries) {
    Eigen::Matrix4d damped = a;
    damped.diagonal() += s.mu * a.diagonal().cwiseMax(1e-12);
    const Params delta = damped.ldlt().solve(-g);
    const Params q = s.p + delta;
    if (!delta.allFinite() || !prob.residuals_at(q, s.rp)) {
      s.mu *= 10;
      continue;
    }
    const double c = prob.cost_of(s.rp);
    if (c < s.cost) {
      // converged: the step moves the box by < 1 µm and turns it by < 10 µrad (≪ 0.01 px here)
      converged = (s.cost - c) < 1e-9 * (1 + s.cost) || (delta.head<3>().norm() < prob.settings.converged_m &&
                                                         std::abs(delta(3)) < prob.settings.converged_rad);
      s.p = q;
      s.r.swap(s.rp);
      s.cost = c;
      s.mu = std::max(1e-7, s.mu * 0.3);
      return true;
    }
    s.mu *= 10;
  }
  return false;
}

// The fitted pose, its cost, and the inliers' (|r| ≤ huber_k·σ) count and RMS residual.
void summarize(const OutlineProblem& prob, const FitState& s, CuboidFit& fit) {
  fit.pose = to_pose(s.p);
  fit.cost = s.cost;
  double sq = 0;
  for (std::size_t j = 0; j < prob.pts.size(); ++j)
    if (std::abs(s.r[j]) <= prob.settings.huber_k * prob.sig(j)) {
      sq += s.r[j] * s.r[j];
      ++fit.inliers;
    }
  fit.rms_px = fit.inliers ? std::sqrt(sq / fit.inliers) : 0.0;
  fit.ok = true;
}

}  // namespace

// Levenberg–Marquardt on the Huber cost by IRLS: at each iteration the Jacobian, the weighted normal
// equations, then a damped step that lowers the cost (or stop).
CuboidFit fit_cuboid_pose(const CuboidView& view, std::span<const Vec2> pts, std::span<const double> sigma,
                          const CuboidPose& start, const CuboidFitSettings& settings) {
  OutlineProblem prob{view, pts, sigma, settings, {}};
  CuboidFit fit;
  fit.pose = start;
  FitState s;
  s.p = to_params(start);
  if (pts.size() < 6 || !prob.residuals_at(s.p, s.r)) return fit;
  s.cost = prob.cost_of(s.r);
  Eigen::Matrix<double, Eigen::Dynamic, 4> jac(pts.size(), 4);
  for (int it = 0; it < settings.max_iterations; ++it) {
    fit.iterations = it + 1;
    if (!jacobian(prob, s, jac)) return fit;
    Eigen::Matrix4d a;
    Eigen::Vector4d g;
    normal_equations(prob, jac, s.r, a, g);
    bool converged = false;
    if (!damped_step(prob, a, g, s, converged) || converged) break;
  }
  summarize(prob, s, fit);
  return fit;
}

}  // namespace vsgrasp::perception
