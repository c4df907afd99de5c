#include "perception/polygon_geometry.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace vsgrasp::perception::geometry {

double signed_area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross2(p[i], p[(i + 1) % p.size()]);
  return 0.5 * a;
}

// For a diagonal (i, k) the best third vertex j ∈ (i, k) and fourth l ∈ (k, i) maximise their triangles
// independently, and both move forward monotonically as k advances (distance to a chord is unimodal along
// a convex arc).
std::vector<Vec2> max_area_quad(const std::vector<Vec2>& p) {
  const int n = static_cast<int>(p.size());
  if (n <= 4) return p;
  const auto at = [&](int i) -> const Vec2& { return p[i % n]; };
  const auto tri = [&](int a, int b, int c) { return cross2(at(b) - at(a), at(c) - at(a)); };  // ≥ 0
  double best = -1;
  std::array<int, 4> idx{0, 1, 2, 3};
  for (int i = 0; i < n; ++i) {
    int j = i + 1, l = i + 3;
    for (int k = i + 2; k < i + n - 1; ++k) {
      if (j >= k) j = k - 1;
      while (j + 1 < k && tri(i, j + 1, k) >= tri(i, j, k)) ++j;
      if (l <= k) l = k + 1;
      while (l + 1 < i + n && tri(k, l + 1, i) >= tri(k, l, i)) ++l;
      const double area = tri(i, j, k) + tri(k, l, i);
      if (area > best) {
        best = area;
        idx = {i, j, k, l};
      }
    }
  }
  return {at(idx[0]), at(idx[1]), at(idx[2]), at(idx[3])};
}

void fit_line(const std::vector<Vec2>& pts, EdgeFit& fit) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : pts) c += p;
  c /= static_cast<double>(pts.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const Vec2& p : pts) cov += (p - c) * (p - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  Vec2 d = es.eigenvectors().col(1);  // largest eigenvalue
  if (d.dot(fit.dir) < 0) d = -d;     // keep the corner-to-corner orientation
  fit.point = c;
  fit.dir = d;
  const Vec2 n(d.y(), -d.x());
  double ss = 0, mx = 0;
  for (const Vec2& p : pts) {
    const double r = std::abs((p - c).dot(n));
    ss += r * r;
    mx = std::max(mx, r);
  }
  fit.rms_px = std::sqrt(ss / pts.size());
  fit.max_dev_px = mx;
  fit.points = static_cast<int>(pts.size());
}

bool intersect(const EdgeFit& a, const EdgeFit& b, Vec2& out) {
  const double den = cross2(a.dir, b.dir);
  if (std::abs(den) < 1e-6) return false;
  const double t = cross2(b.point - a.point, b.dir) / den;
  out = a.point + t * a.dir;
  return true;
}

std::array<int, 4> clockwise_order(const std::array<Vec2, 4>& px) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : px) c += p / 4.0;
  std::array<double, 4> key{};
  for (int i = 0; i < 4; ++i) {
    // angle from the start of the top-left sector (pointing left, -180 deg), increasing clockwise on screen
    const double a = std::atan2(px[i].y() - c.y(), px[i].x() - c.x());
    key[i] = std::fmod(a + std::numbers::pi, 2.0 * std::numbers::pi);
  }
  std::array<int, 4> order{0, 1, 2, 3};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  return order;
}

int first_corner(const Vec2* quad) { return clockwise_order({quad[0], quad[1], quad[2], quad[3]})[0]; }

}  // namespace vsgrasp::perception::geometry
