#include "perception/cuboid_view.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vsgrasp::perception {

using geometry::Vec2;

CuboidView::CuboidView(const PinholeIntrinsics& intrinsics, const Eigen::Vector3d& size_m,
                       const Eigen::Vector3d& up_in_camera)
    : k_(intrinsics), size_(size_m) {
  check_intrinsics(k_);
  if (!size_.allFinite() || !(size_.minCoeff() > 0)) {
    std::ostringstream msg;
    msg << "CuboidView: the box's size must be finite and > 0, got " << size_.transpose() << " m";
    throw std::invalid_argument(msg.str());
  }
  if (!up_in_camera.allFinite() || !(up_in_camera.norm() > 1e-9))
    throw std::invalid_argument(
        "CuboidView: the plane's normal in the camera frame must be finite, non-zero");
  up_ = up_in_camera.normalized();
  // e1: the camera's x axis in the plane (or its y axis when x is nearly vertical)
  Eigen::Vector3d a = Eigen::Vector3d::UnitX();
  if (std::abs(a.dot(up_)) > 0.9) a = Eigen::Vector3d::UnitY();
  e1_ = (a - a.dot(up_) * up_).normalized();
  e2_ = up_.cross(e1_);
}

std::array<Eigen::Vector3d, 8> CuboidView::vertices(const CuboidPose& p) const {
  const Eigen::Vector3d centre = p.x_m * e1_ + p.y_m * e2_ - p.height_m * up_;
  const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
  const Eigen::Vector3d ax = 0.5 * size_.x() * (c * e1_ + s * e2_);
  const Eigen::Vector3d ay = 0.5 * size_.y() * (-s * e1_ + c * e2_);
  const Eigen::Vector3d down = -size_.z() * up_;
  std::array<Eigen::Vector3d, 8> v;
  v[0] = centre + ax + ay;
  v[1] = centre - ax + ay;
  v[2] = centre - ax - ay;
  v[3] = centre + ax - ay;
  for (int i = 0; i < 4; ++i) v[4 + i] = v[i] + down;
  return v;
}

bool CuboidView::project(const CuboidPose& pose, std::array<Vec2, 8>& px) const {
  const auto v = vertices(pose);
  for (int i = 0; i < 8; ++i) {
    if (!(v[i].z() > k_.near_m)) return false;
    px[i] = Vec2(k_.fx * v[i].x() / v[i].z() + k_.cx, k_.fy * v[i].y() / v[i].z() + k_.cy);
  }
  return true;
}

bool CuboidView::silhouette(const CuboidPose& pose, std::vector<Vec2>& hull) const {
  std::array<Vec2, 8> px;
  if (!project(pose, px)) return false;
  hull = geometry::convex_hull(std::vector<Vec2>(px.begin(), px.end()));
  return hull.size() >= 3;
}

CuboidPose CuboidView::pose_on_ray(const Vec2& px, double height_m, double yaw_rad) const {
  const Eigen::Vector3d ray((px.x() - k_.cx) / k_.fx, (px.y() - k_.cy) / k_.fy, 1.0);
  const double down = -ray.dot(up_);  // > 0 for a ray that goes down towards the plane
  const Eigen::Vector3d top = ray * (height_m / std::max(down, 1e-6));
  return CuboidPose{top.dot(e1_), top.dot(e2_), height_m, yaw_rad};
}

namespace geometry {

std::vector<Vec2> convex_hull(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  // Andrew's monotone chain; cross > 0 keeps a left turn in (x, y) axes, i.e. clockwise on screen (v down)
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  const auto turn = [](const Vec2& o, const Vec2& a, const Vec2& b) { return cross2(a - o, b - o); };
  for (const Vec2& q : p) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], q) <= 0) --k;
    h[k++] = q;
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  if (signed_area(h) < 0) std::reverse(h.begin(), h.end());
  return h;
}

}  // namespace geometry
}  // namespace vsgrasp::perception
