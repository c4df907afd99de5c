#include "sim/render/lighting.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

namespace vsgrasp::render {
namespace {

template <typename T>
[[noreturn]] void fail(const std::string& field, const T& value, const std::string& range) {
  std::ostringstream msg;
  msg << "Renderer::render: Scene::" << field << " = " << value << " is out of range, expected " << range;
  throw std::invalid_argument(msg.str());
}

void check_at_least(const std::string& field, double value, double lo, const std::string& range) {
  if (!(std::isfinite(value) && value >= lo)) fail(field, value, range);
}

void check_within(const std::string& field, double value, double lo, double hi, const std::string& range) {
  if (!(std::isfinite(value) && value >= lo && value <= hi)) fail(field, value, range);
}

// Rotation whose rows are the x, y, z axes of a GL eye frame looking along `forward` (unit).
Eigen::Matrix3d eye_rows(const Eigen::Vector3d& forward) {
  const Eigen::Vector3d z = -forward;
  const Eigen::Vector3d up = std::abs(z.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x = up.cross(z).normalized();
  Eigen::Matrix3d r;
  r.row(0) = x.transpose();
  r.row(1) = z.cross(x).transpose();
  r.row(2) = z.transpose();
  return r;
}

// (clip x, y, z, w) → (u, v, window depth, 1)·w
Eigen::Matrix4d texture_T_clip() {
  Eigen::Matrix4d b = 0.5 * Eigen::Matrix4d::Identity();
  b.block<3, 1>(0, 3).setConstant(0.5);
  b(3, 3) = 1.0;
  return b;
}

struct Rect {
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  void add(double x, double y, double r = 0.0) {
    lo[0] = std::min(lo[0], x - r);
    lo[1] = std::min(lo[1], y - r);
    hi[0] = std::max(hi[0], x + r);
    hi[1] = std::max(hi[1], y + r);
  }
  bool valid() const { return lo[0] < hi[0] && lo[1] < hi[1]; }
};

// A convex polyhedron by its corners, edges and outward face planes (n·x ≤ d inside).
struct Convex {
  std::vector<Eigen::Vector3d> corners;
  std::vector<std::pair<int, int>> edges;
  std::vector<Eigen::Vector4d> planes;  // (n, d)
  bool contains(const Eigen::Vector3d& x, double tol) const {
    for (const Eigen::Vector4d& p : planes)
      if (p.head<3>().dot(x) > p.w() + tol) return false;
    return true;
  }
};

// Corners 0..7 with bit i of the index choosing −/+ along axis i: the 12 edges and 6 planes of a box
// (or of a frustum given by the same corner order).
Convex hexahedron(const std::vector<Eigen::Vector3d>& corners) {
  Convex c;
  c.corners = corners;
  for (int i = 0; i < 8; ++i)
    for (int axis = 0; axis < 3; ++axis)
      if (!(i & (1 << axis))) c.edges.emplace_back(i, i | (1 << axis));
  const Eigen::Vector3d centre =
      std::accumulate(corners.begin(), corners.end(), Eigen::Vector3d(0, 0, 0)) / 8.0;
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      int face[4], k = 0;
      for (int i = 0; i < 8; ++i)
        if (((i >> axis) & 1) == side) face[k++] = i;
      // plane through the face (its corners 0, 1, 2 span it: they differ along the two other axes)
      Eigen::Vector3d n = (corners[face[1]] - corners[face[0]]).cross(corners[face[2]] - corners[face[0]]);
      if (n.dot(corners[face[0]] - centre) < 0) n = -n;
      n.normalize();
      c.planes.emplace_back(n.x(), n.y(), n.z(), n.dot(corners[face[0]]));
    }
  return c;
}

// The box of a primitive (a cylinder's: the square prism around it), world frame.
struct OrientedBox {
  Eigen::Vector3d centre;
  Eigen::Matrix3d axes;  // columns
  Eigen::Vector3d half;
  // half-width of the projection onto the unit vector a
  double radius_along(const Eigen::Vector3d& a) const { return (axes.transpose() * a).cwiseAbs().dot(half); }
};

OrientedBox primitive_box(const Primitive& p) {
  OrientedBox b{p.world_T_shape.translation(), p.world_T_shape.linear(), 0.5 * p.size_m};
  if (p.shape == Shape::kCylinder) b.half = Eigen::Vector3d(p.size_m.x(), p.size_m.x(), 0.5 * p.size_m.z());
  return b;
}

Convex hexahedron(const OrientedBox& b) {
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i)
    corners.push_back(b.centre + b.axes * Eigen::Vector3d(i & 1 ? b.half.x() : -b.half.x(),
                                                          i & 2 ? b.half.y() : -b.half.y(),
                                                          i & 4 ? b.half.z() : -b.half.z()));
  return hexahedron(corners);
}

// Whether box q may lie in the shadow of box p for light along d (unit): whether q overlaps p swept
// along +d by more than `tol` [m] (separating-axis test over both boxes' face normals, the sweep's side
// normals and the edge cross products). So a box resting on another (the cube on the tray) does not make
// the lower one a caster for it.
bool may_shadow(const OrientedBox& p, const OrientedBox& q, const Eigen::Vector3d& d, double tol) {
  const auto separated = [&](const Eigen::Vector3d& axis) {
    const double norm = axis.norm();
    if (norm < 1e-9) return false;
    const Eigen::Vector3d a = axis / norm;
    const double pc = a.dot(p.centre), pr = p.radius_along(a), qc = a.dot(q.centre), qr = q.radius_along(a);
    const double ad = a.dot(d);
    const double p_lo = ad < -1e-12 ? -std::numeric_limits<double>::infinity() : pc - pr;
    const double p_hi = ad > 1e-12 ? std::numeric_limits<double>::infinity() : pc + pr;
    return qc - qr >= p_hi - tol || qc + qr <= p_lo + tol;
  };
  for (int i = 0; i < 3; ++i) {
    if (separated(p.axes.col(i)) || separated(q.axes.col(i))) return false;
    if (separated(p.axes.col(i).cross(d)) || separated(d.cross(q.axes.col(i)))) return false;
    for (int j = 0; j < 3; ++j)
      if (separated(p.axes.col(i).cross(q.axes.col(j)))) return false;
  }
  return true;
}

// The view frustum from near_m to far_m (pixel borders ±0.5 px, plus a 2 px margin), world frame.
Convex view_frustum(const Camera& camera) {
  const Intrinsics& k = camera.intrinsics;
  const double m = 2.0;
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i) {
    const double u = i & 1 ? k.width - 0.5 + m : -0.5 - m, v = i & 2 ? k.height - 0.5 + m : -0.5 - m;
    const double z = i & 4 ? k.far_m : k.near_m;
    corners.push_back(camera.world_T_optical *
                      Eigen::Vector3d((u - k.cx) / k.fx * z, (v - k.cy) / k.fy * z, z));
  }
  return hexahedron(corners);
}

// Adds the corners of the intersection of two convex polyhedra: corners of each inside the other, and
// the crossings of the edges of each with the face planes of the other that lie inside both.
template <class Add>
void intersection_corners(const Convex& a, const Convex& b, double tol, Add&& add) {
  const auto one_way = [&](const Convex& x, const Convex& y) {
    for (const Eigen::Vector3d& c : x.corners)
      if (y.contains(c, tol)) add(c);
    for (const auto& [i, j] : x.edges) {
      const Eigen::Vector3d p = x.corners[i], q = x.corners[j];
      for (const Eigen::Vector4d& plane : y.planes) {
        const double dp = plane.head<3>().dot(p) - plane.w(), dq = plane.head<3>().dot(q) - plane.w();
        if ((dp > 0) == (dq > 0) || dp == dq) continue;
        const Eigen::Vector3d c = p + (dp / (dp - dq)) * (q - p);
        if (x.contains(c, tol) && y.contains(c, tol)) add(c);
      }
    }
  };
  one_way(a, b);
  one_way(b, a);
}

// Each primitive's box and bounding radius, and the part of the box the camera can see (box ∩ view
// frustum): its rectangle in the light's image plane and its deepest point along the light.
struct SeenBoxes {
  std::vector<OrientedBox> boxes;
  std::vector<double> radius;
  std::vector<Rect> seen;
  std::vector<double> seen_far;  // deepest seen point along d
};

SeenBoxes seen_boxes(const Scene& scene, const Camera& camera, const Eigen::Vector3d& d,
                     const Eigen::Matrix3d& light_R_world) {
  const Eigen::Isometry3d optical_T_world = camera.world_T_optical.inverse();
  const Intrinsics& k = camera.intrinsics;
  const std::size_t n = scene.primitives.size();
  const Convex frustum = view_frustum(camera);
  SeenBoxes s;
  s.seen.resize(n);
  s.seen_far.assign(n, -std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    const Primitive& p = scene.primitives[i];
    s.boxes.push_back(primitive_box(p));
    s.radius.push_back(bounding_radius(p));
    if (outside_frustum(optical_T_world * p.world_T_shape.translation(), s.radius[i], k)) continue;
    const double tol = 1e-9 * (1.0 + s.boxes[i].centre.norm() + bounding_radius(p));
    intersection_corners(hexahedron(s.boxes[i]), frustum, tol, [&](const Eigen::Vector3d& c) {
      const Eigen::Vector3d q = light_R_world * c;
      s.seen[i].add(q.x(), q.y());
      s.seen_far[i] = std::max(s.seen_far[i], d.dot(c));
    });
  }
  return s;
}

// The casters (boxes that may shadow another box the camera sees, keyed by depth along d for the draw
// order), the region where a seen box meets a caster's footprint (a caster's shadow lies within its
// footprint in the light's image plane), and the depth range along d from the casters to what they
// shadow.
struct CasterFit {
  Rect region;
  double s_min = std::numeric_limits<double>::infinity(), s_max = -s_min;
  std::vector<std::pair<double, std::size_t>> order;
};

// Whether box i may shadow some other seen box; adds where it does to fit.region and their depths to
// fit.s_max.
bool add_shadowed(std::size_t i, const Rect& footprint, const SeenBoxes& s, const Eigen::Vector3d& d,
                  CasterFit& fit) {
  const double touch_tol_m = 5e-4;
  bool caster = false;
  for (std::size_t j = 0; j < s.boxes.size(); ++j) {
    if (j == i || !s.seen[j].valid()) continue;
    // quick reject: j's sphere off the sweep of i's sphere along d
    const Eigen::Vector3d between = s.boxes[j].centre - s.boxes[i].centre;
    const double along = d.dot(between), reach = s.radius[i] + s.radius[j];
    if (along < -reach || (between - along * d).squaredNorm() > reach * reach) continue;
    if (!may_shadow(s.boxes[i], s.boxes[j], d, touch_tol_m)) continue;
    Rect shadowed;
    for (int a = 0; a < 2; ++a) {
      shadowed.lo[a] = std::max(s.seen[j].lo[a], footprint.lo[a]);
      shadowed.hi[a] = std::min(s.seen[j].hi[a], footprint.hi[a]);
    }
    if (!shadowed.valid()) continue;
    fit.region.add(shadowed.lo[0], shadowed.lo[1]);
    fit.region.add(shadowed.hi[0], shadowed.hi[1]);
    fit.s_max = std::max(fit.s_max, s.seen_far[j]);
    caster = true;
  }
  return caster;
}

CasterFit fit_casters(const SeenBoxes& s, const Eigen::Vector3d& d, const Eigen::Matrix3d& light_R_world) {
  CasterFit fit;
  for (std::size_t i = 0; i < s.boxes.size(); ++i) {
    // i's footprint in the light's image plane and its nearest point along d
    Rect footprint;
    const Convex corners = hexahedron(s.boxes[i]);
    double near_s = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& c : corners.corners) {
      const Eigen::Vector3d q = light_R_world * c;
      footprint.add(q.x(), q.y());
      near_s = std::min(near_s, d.dot(c));
    }
    if (!add_shadowed(i, footprint, s, d, fit)) continue;
    fit.s_min = std::min(fit.s_min, near_s);
    fit.order.emplace_back(d.dot(s.boxes[i].centre), i);
  }
  return fit;
}

// The orthographic light view over fit.region (its depth range already padded): a square of quantised
// edge (a margin of two texels for the centre's rounding), centre on the texel grid.
void set_directional_view(const CasterFit& fit, const Eigen::Vector3d& d,
                          const Eigen::Matrix3d& light_R_world, int map_size, ShadowView& view) {
  const Rect& region = fit.region;
  const double s_min = fit.s_min, s_max = fit.s_max;
  const double extent =
      std::max(region.hi[0] - region.lo[0], region.hi[1] - region.lo[1]) * (1.0 + 4.0 / map_size);
  const double edge = std::exp2(std::ceil(4.0 * std::log2(extent)) / 4.0);
  const double texel = edge / map_size;
  double centre[2];
  for (int a = 0; a < 2; ++a) centre[a] = texel * std::round(0.5 * (region.lo[a] + region.hi[a]) / texel);

  // world → (u, v, depth): u = (x_l − x0)/edge, v = (y_l − y0)/edge, depth = (d·p − s_min)/range
  Eigen::Matrix4d t = Eigen::Matrix4d::Zero();
  t.block<1, 3>(0, 0) = light_R_world.row(0) / edge;
  t(0, 3) = -(centre[0] - 0.5 * edge) / edge;
  t.block<1, 3>(1, 0) = light_R_world.row(1) / edge;
  t(1, 3) = -(centre[1] - 0.5 * edge) / edge;
  t.block<1, 3>(2, 0) = d.transpose() / (s_max - s_min);
  t(2, 3) = -s_min / (s_max - s_min);
  t(3, 3) = 1.0;
  view.empty = false;
  view.texture_T_world = t;
  view.clip_T_world = texture_T_clip().inverse() * t;
  view.bias_per_m = 1.0 / (s_max - s_min);
  view.texel_m = texel;
  for (const auto& [s, i] : fit.order) view.casters.push_back(i);
}

// Receivers: what the camera sees of each box; casters: what may shadow them; then the square and depth
// range that hold those shadows.
ShadowView fit_directional(const Scene& scene, const Camera& camera, int map_size) {
  ShadowView view;
  const Eigen::Vector3d d = scene.light_dir.normalized();  // from the light into the scene
  const Eigen::Matrix3d light_R_world = eye_rows(d);
  const SeenBoxes seen = seen_boxes(scene, camera, d, light_R_world);
  CasterFit fit = fit_casters(seen, d, light_R_world);
  if (!fit.region.valid()) return view;  // nothing seen can be shadowed
  std::sort(fit.order.begin(), fit.order.end());
  fit.s_max = std::max(fit.s_max, fit.s_min);
  const double pad = 1e-3 + 0.01 * (fit.s_max - fit.s_min);
  fit.s_min -= pad;
  fit.s_max += pad;
  set_directional_view(fit, d, light_R_world, map_size, view);
  return view;
}

// The point light's axis (to the centre of the box around all bounding spheres), half-angle (the widest
// sphere's, at most 80°) and near/far (from the spheres); far ≤ 0 when everything is behind the light.
struct PointFrustum {
  Eigen::Vector3d axis;
  Eigen::Vector3d bounds_centre;
  double half_angle = 0, near = 0, far = 0;
};

PointFrustum point_frustum(const Scene& scene, const Eigen::Vector3d& light) {
  Eigen::AlignedBox3d bounds;
  for (const Primitive& p : scene.primitives) {
    const double r = bounding_radius(p);
    bounds.extend(p.world_T_shape.translation() + Eigen::Vector3d::Constant(r));
    bounds.extend(p.world_T_shape.translation() - Eigen::Vector3d::Constant(r));
  }
  Eigen::Vector3d axis = bounds.center() - light;
  axis = axis.norm() > 1e-9 ? axis.normalized() : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());

  // half-angle, near and far from the spheres
  const double max_half_angle = 80.0 * std::numbers::pi / 180.0;
  double half_angle = 1.0 * std::numbers::pi / 180.0, near = std::numeric_limits<double>::infinity(), far = 0;
  for (const Primitive& p : scene.primitives) {
    const Eigen::Vector3d to = p.world_T_shape.translation() - light;
    const double r = bounding_radius(p), dist = to.norm();
    const double off_axis = dist > 1e-12 ? std::acos(std::clamp(axis.dot(to) / dist, -1.0, 1.0)) : 0.0;
    const double spread = dist > r ? std::asin(r / dist) : 0.5 * std::numbers::pi;
    half_angle = std::max(half_angle, std::min(off_axis + spread, max_half_angle));
    near = std::min(near, axis.dot(to) - r);
    far = std::max(far, axis.dot(to) + r);
  }
  return {axis, bounds.center(), half_angle, near, far};
}

// The primitives whose spheres reach into the frustum, nearest to the light first.
std::vector<std::size_t> point_casters(const Scene& scene, const Eigen::Vector3d& light,
                                       const PointFrustum& pf) {
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& p = scene.primitives[i];
    const Eigen::Vector3d to = p.world_T_shape.translation() - light;
    const double r = bounding_radius(p), dist = to.norm();
    if (pf.axis.dot(to) + r < pf.near) continue;
    if (dist > r) {
      const double off_axis = std::acos(std::clamp(pf.axis.dot(to) / dist, -1.0, 1.0));
      if (off_axis - std::asin(r / dist) > pf.half_angle) continue;
    }
    order.emplace_back(dist, i);
  }
  std::sort(order.begin(), order.end());
  std::vector<std::size_t> casters;
  for (const auto& [dist, i] : order) casters.push_back(i);
  return casters;
}

// Frustum of the spheres, the casters inside it, then the square symmetric perspective view.
ShadowView fit_point(const Scene& scene, int map_size) {
  ShadowView view;
  const Eigen::Vector3d light = scene.lighting.position_m;
  if (scene.primitives.empty()) return view;
  PointFrustum pf = point_frustum(scene, light);
  if (!(pf.far > 0)) return view;  // everything behind the light
  pf.far *= 1.01;
  pf.near = std::max(pf.near, 1e-3 * pf.far);
  const std::vector<std::size_t> casters = point_casters(scene, light, pf);
  const double near = pf.near, far = pf.far, half_angle = pf.half_angle;

  Eigen::Matrix4d view_T_world = Eigen::Matrix4d::Identity();
  const Eigen::Matrix3d rows = eye_rows(pf.axis);
  view_T_world.block<3, 3>(0, 0) = rows;
  view_T_world.block<3, 1>(0, 3) = -rows * light;
  const double f = 1.0 / std::tan(half_angle);
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  proj(0, 0) = f;
  proj(1, 1) = f;
  proj(2, 2) = -(far + near) / (far - near);
  proj(2, 3) = -2.0 * far * near / (far - near);
  proj(3, 2) = -1.0;
  view.empty = false;
  view.clip_T_world = proj * view_T_world;
  view.texture_T_world = texture_T_clip() * view.clip_T_world;
  view.bias_per_m = far * near / (far - near);  // d(window depth)/d(w) = fn / ((f − n) w²)
  view.texel_m = 2.0 * pf.axis.dot(pf.bounds_centre - light) * std::tan(half_angle) / map_size;
  view.casters = casters;
  return view;
}

}  // namespace

void check_lighting(const Scene& scene) {
  const Eigen::Vector3d& d = scene.light_dir;
  if (!(d.allFinite() && d.norm() > 1e-12)) {
    std::ostringstream v;
    v << "(" << d.transpose() << ")";
    fail("light_dir", v.str(), "a finite, non-zero direction (from the light into the scene)");
  }
  const Lighting& l = scene.lighting;
  if (l.mode != LightingMode::kFlat && l.mode != LightingMode::kLit)
    fail("lighting.mode", static_cast<int>(l.mode), "kFlat or kLit");
  if (l.type != LightType::kDirectional && l.type != LightType::kPoint)
    fail("lighting.type", static_cast<int>(l.type), "kDirectional or kPoint");
  if (!l.position_m.allFinite()) {
    std::ostringstream v;
    v << "(" << l.position_m.transpose() << ")";
    fail("lighting.position_m", v.str(), "a finite point [m]");
  }
  check_at_least("lighting.intensity", l.intensity, 0.0, "a finite value >= 0");
  check_at_least("lighting.ambient", l.ambient, 0.0, "a finite value >= 0");
  check_at_least("lighting.diffuse", l.diffuse, 0.0, "a finite value >= 0");
  check_at_least("lighting.specular", l.specular, 0.0, "a finite value >= 0");
  check_within("lighting.shininess", l.shininess, 1.0, 1e4, "a value in [1, 10000]");
  if (l.shadow_map_size < 64 || l.shadow_map_size > 8192)
    fail("lighting.shadow_map_size", l.shadow_map_size, "texels per side in [64, 8192]");
  check_within("lighting.shadow_bias_m", l.shadow_bias_m, 0.0, 1.0, "metres in [0, 1]");
  check_within("lighting.shadow_slope_bias", l.shadow_slope_bias, 0.0, 100.0, "a factor in [0, 100]");
  for (const Primitive& p : scene.primitives)
    if (!(std::isfinite(p.specular) && p.specular >= 0.0f))
      fail("primitives['" + p.name + "'].specular", p.specular, "a finite factor >= 0");
}

double bounding_radius(const Primitive& p) {
  if (p.shape == Shape::kBox) return 0.5 * p.size_m.norm();
  return std::hypot(p.size_m.x(), 0.5 * p.size_m.z());
}

// near/far at optical z = near_m/far_m, sides through the optical centre at the image borders
// u = −0.5 − m, W − 0.5 + m, v = −0.5 − m, H − 0.5 + m (m = 2 px margin)
bool outside_frustum(const Eigen::Vector3d& c, double r, const Intrinsics& k) {
  if (c.z() + r < k.near_m || c.z() - r > k.far_m) return true;
  const double m = 2.0;
  // inside the side half-spaces where n·c ≥ 0, e.g. u ≥ −0.5 − m ⇔ fx·x + (cx + 0.5 + m)·z ≥ 0 (z > 0)
  const Eigen::Vector3d normals[4] = {{k.fx, 0.0, k.cx + 0.5 + m},
                                      {-k.fx, 0.0, k.width - 0.5 + m - k.cx},
                                      {0.0, k.fy, k.cy + 0.5 + m},
                                      {0.0, -k.fy, k.height - 0.5 + m - k.cy}};
  for (const Eigen::Vector3d& n : normals)
    if (n.dot(c) < -r * n.norm()) return true;
  return false;
}

ShadowView fit_shadow_view(const Scene& scene, const Camera& camera, int map_size) {
  if (scene.lighting.type == LightType::kPoint) return fit_point(scene, map_size);
  return fit_directional(scene, camera, map_size);
}

}  // namespace vsgrasp::render
