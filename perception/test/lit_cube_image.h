// Synthetic lit images of a one-colour cube on a tray, drawn here without the renderer: per-pixel Lambert
// + Blinn-Phong under a directional light (sim/render/scene.h's kLit formula), the cube's hard shadow on
// the tray, optional dark occluder polygons and a shadow patch on the top; exact area coverage at the
// polygon edges (8×8 samples per boundary pixel, pixel centres at integer coordinates); then a centred
// linear motion blur, Gaussian noise and 8-bit rounding. The top face's true corners come with it.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

namespace vsgrasp::perception::test {

using Poly = std::vector<Eigen::Vector2d>;  // convex, image pixels

struct LitCubeSpec {
  int width = 640, height = 480;
  double fx = 497.0, fy = 497.0, cx = 319.5, cy = 239.5;
  Eigen::Isometry3d world_T_cam = Eigen::Isometry3d::Identity();   // optical frame: x right, y down, z ahead
  Eigen::Isometry3d world_T_cube = Eigen::Isometry3d::Identity();  // centre of the cube's base, z up
  double edge_m = 0.05, height_m = 0.03;                           // the tray's top is the plane z = 0
  Eigen::Vector3d body_rgb{0.8, 0.15, 0.1}, tray_rgb{0.35, 0.4, 0.6}, table_rgb{0.6, 0.55, 0.5};
  Eigen::Vector3d to_light = Eigen::Vector3d(0.3, 0.2, 1.0).normalized();
  double ambient = 0.35, diffuse = 0.65, specular = 0.2, shininess = 32.0;
  bool cube_shadow = true;
  /// Image half-plane {p : (p − table_point)·table_normal > 0} shows the table instead of the tray.
  bool table = false;
  Eigen::Vector2d table_point{0, 0}, table_normal{1, 0};
  /// Dark polygons in front of everything (fingers), drawn in occluder_rgb × (ambient + diffuse).
  std::vector<Poly> occluders;
  Eigen::Vector3d occluder_rgb{0.12, 0.12, 0.12};
  /// Parts of the top face in shadow (ambient only), e.g. the gripper's.
  std::vector<Poly> top_shadows;
  Eigen::Vector2d blur_px{0, 0};  // motion blur: the segment from −blur/2 to +blur/2 (truth unchanged)
  double noise_sigma = 0;         // Gaussian noise per channel [grey levels]
  std::uint64_t seed = 1;
};

struct LitCubeImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
  /// The top face's corners in the image and the world, counter-clockwise about +z in the world.
  std::array<Eigen::Vector2d, 4> top_px{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                        Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  std::array<Eigen::Vector3d, 4> top_w{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                       Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  int sides_visible = 0;
};

namespace detail {

inline bool inside(const Poly& p, const Eigen::Vector2d& x) {
  // convex polygon of either orientation
  int pos = 0, neg = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d e = p[(i + 1) % p.size()] - p[i], r = x - p[i];
    const double c = e.x() * r.y() - e.y() * r.x();
    pos += c > 0;
    neg += c < 0;
    if (pos && neg) return false;
  }
  return true;
}

inline Poly convex_hull(std::vector<Eigen::Vector2d> pts) {
  std::sort(pts.begin(), pts.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  Poly h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace detail

/// Centred linear motion kernel: the segment from −shift/2 to +shift/2, sampled every 1/8 px and splatted
/// bilinearly; odd size, anchor at the centre, weights sum to 1.
inline cv::Mat centred_line_kernel(const Eigen::Vector2d& shift) {
  const int r = static_cast<int>(std::ceil(0.5 * shift.cwiseAbs().maxCoeff())) + 1;
  cv::Mat k = cv::Mat::zeros(2 * r + 1, 2 * r + 1, CV_32F);
  const int n = std::max(2, static_cast<int>(std::ceil(8 * shift.norm())) + 1);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p = shift * (static_cast<double>(i) / (n - 1) - 0.5) + Eigen::Vector2d(r, r);
    const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
    const double ax = p.x() - x, ay = p.y() - y;
    k.at<float>(y, x) += static_cast<float>((1 - ax) * (1 - ay) / n);
    k.at<float>(y, x + 1) += static_cast<float>(ax * (1 - ay) / n);
    k.at<float>(y + 1, x) += static_cast<float>((1 - ax) * ay / n);
    k.at<float>(y + 1, x + 1) += static_cast<float>(ax * ay / n);
  }
  return k;
}

inline LitCubeImage render_lit_cube(const LitCubeSpec& s) {
  using V2 = Eigen::Vector2d;
  using V3 = Eigen::Vector3d;
  LitCubeImage out;
  out.width = s.width;
  out.height = s.height;
  const Eigen::Isometry3d cam_T_world = s.world_T_cam.inverse();
  const V3 cam_pos = s.world_T_cam.translation();
  const auto project = [&](const V3& pw) {
    const V3 p = cam_T_world * pw;
    return V2(s.fx * p.x() / p.z() + s.cx, s.fy * p.y() / p.z() + s.cy);
  };
  const auto ray = [&](const V2& px) {  // world direction of the ray through pixel px
    return (s.world_T_cam.linear() * V3((px.x() - s.cx) / s.fx, (px.y() - s.cy) / s.fy, 1.0)).normalized();
  };
  // cube corners: k = 0..3 bottom, 4..7 top, counter-clockwise about +z
  const double e = s.edge_m / 2;
  const double sx[4] = {-e, e, e, -e}, sy[4] = {-e, -e, e, e};
  std::array<V3, 8> cw;
  for (int k = 0; k < 4; ++k) {
    cw[k] = s.world_T_cube * V3(sx[k], sy[k], 0);
    cw[k + 4] = s.world_T_cube * V3(sx[k], sy[k], s.height_m);
  }
  struct Face {
    Poly poly;
    V3 n, p0;  // normal and a point of the face's plane (world)
  };
  std::vector<Face> faces;
  const auto add_face = [&](std::array<int, 4> idx, const V3& n) {
    const V3 c = 0.25 * (cw[idx[0]] + cw[idx[1]] + cw[idx[2]] + cw[idx[3]]);
    if ((cam_pos - c).dot(n) <= 0) return;
    Face f;
    for (int i : idx) f.poly.push_back(project(cw[i]));
    f.n = n;
    f.p0 = c;
    faces.push_back(f);
  };
  const V3 up = s.world_T_cube.linear() * V3::UnitZ();
  add_face({4, 5, 6, 7}, up);  // the top first
  for (int k = 0; k < 4; ++k) {
    const V3 n = (0.5 * (cw[k] + cw[(k + 1) % 4]) - s.world_T_cube.translation()).normalized();
    add_face({k, (k + 1) % 4, (k + 1) % 4 + 4, k + 4}, V3(n.x(), n.y(), 0).normalized());
  }
  out.sides_visible = static_cast<int>(faces.size()) - 1;
  for (int k = 0; k < 4; ++k) {
    out.top_w[k] = cw[k + 4];
    out.top_px[k] = project(cw[k + 4]);
  }
  Poly shadow;
  if (s.cube_shadow) {
    std::vector<V2> pts;
    for (const V3& p : cw) {
      const V3 q = p - (p.z() / s.to_light.z()) * s.to_light;
      pts.push_back(project(V3(q.x(), q.y(), 0)));
    }
    shadow = detail::convex_hull(pts);
  }
  const V3 body = s.body_rgb, tray = s.tray_rgb, table = s.table_rgb;
  const auto shade = [&](const V3& rgb, const V3& n, const V3& p, bool lit) -> V3 {
    V3 c = rgb * s.ambient;
    const double nl = n.dot(s.to_light);
    if (lit && nl > 0) {
      const V3 v = (cam_pos - p).normalized();
      const V3 hv = (s.to_light + v).normalized();
      c +=
          rgb * (s.diffuse * nl) + V3::Constant(s.specular * std::pow(std::max(0.0, n.dot(hv)), s.shininess));
    }
    return c.cwiseMax(0.0).cwiseMin(1.0);
  };
  const auto plane_point = [&](const V2& px, const V3& n, const V3& p0) {
    const V3 d = ray(px);
    return V3(cam_pos + d * ((p0 - cam_pos).dot(n) / d.dot(n)));
  };
  const V3 occluder = (s.occluder_rgb * (s.ambient + s.diffuse)).cwiseMin(1.0);
  // what a point shows: label 0 tray (or table), 1 the cube's shadow on it, 2 + f face f, 100 + o occluder o
  const auto label_at = [&](const V2& x) {
    for (std::size_t o = 0; o < s.occluders.size(); ++o)
      if (detail::inside(s.occluders[o], x)) return 100 + static_cast<int>(o);
    for (std::size_t f = 0; f < faces.size(); ++f)
      if (detail::inside(faces[f].poly, x)) return 2 + static_cast<int>(f);
    return !shadow.empty() && detail::inside(shadow, x) ? 1 : 0;
  };
  const auto colour_of = [&](int label, const V2& x) -> V3 {
    if (label >= 100) return occluder;
    if (label >= 2) {
      const Face& f = faces[label - 2];
      bool lit = true;
      if (label == 2)
        for (const Poly& sh : s.top_shadows) lit = lit && !detail::inside(sh, x);
      return shade(body, f.n, plane_point(x, f.n, f.p0), lit);
    }
    const bool on_table = s.table && (x - s.table_point).dot(s.table_normal) > 0;
    return shade(on_table ? table : tray, V3::UnitZ(), plane_point(x, V3::UnitZ(), V3::Zero()), label == 0);
  };
  std::vector<const Poly*> polys;
  for (const Face& f : faces) polys.push_back(&f.poly);
  if (!shadow.empty()) polys.push_back(&shadow);
  for (const Poly& o : s.occluders) polys.push_back(&o);
  for (const Poly& o : s.top_shadows) polys.push_back(&o);
  Poly table_line;
  if (s.table) {
    const V2 t(-s.table_normal.y(), s.table_normal.x());
    table_line = {s.table_point - 2000 * t, s.table_point + 2000 * t};
  }
  // pixels within ~1.5 px of a polygon edge get area sampling (a superset of those the edge touches)
  cv::Mat boundary = cv::Mat::zeros(s.height, s.width, CV_8U);
  constexpr int kShift = 4;
  const auto fixed = [](const V2& p) {
    return cv::Point(static_cast<int>(std::lround(p.x() * (1 << kShift))),
                     static_cast<int>(std::lround(p.y() * (1 << kShift))));
  };
  for (const Poly* p : polys)
    for (std::size_t i = 0; i < p->size(); ++i)
      cv::line(boundary, fixed((*p)[i]), fixed((*p)[(i + 1) % p->size()]), cv::Scalar(255), 3, cv::LINE_8,
               kShift);
  if (s.table)
    cv::line(boundary, fixed(table_line[0]), fixed(table_line[1]), cv::Scalar(255), 3, cv::LINE_8, kShift);
  // labels away from the edges by filling the regions in drawing order (exact where no edge is near)
  cv::Mat labels = cv::Mat::zeros(s.height, s.width, CV_8U);
  const auto fill = [&](const Poly& p, int label) {
    std::vector<cv::Point> pts;
    for (const V2& v : p) pts.push_back(fixed(v));
    cv::fillConvexPoly(labels, pts, cv::Scalar(label), cv::LINE_8, kShift);
  };
  if (!shadow.empty()) fill(shadow, 1);
  for (std::size_t f = 0; f < faces.size(); ++f) fill(faces[f].poly, 2 + static_cast<int>(f));
  for (std::size_t o = 0; o < s.occluders.size(); ++o) fill(s.occluders[o], 100 + static_cast<int>(o));
  // the lit tray and table vary smoothly (the highlight): shaded on a grid every kGrid px, interpolated
  constexpr int kGrid = 8;
  const int gw = s.width / kGrid + 2, gh = s.height / kGrid + 2;
  std::vector<V3> grid_tray(static_cast<std::size_t>(gw) * gh), grid_table(grid_tray.size());
  for (int gy = 0; gy < gh; ++gy)
    for (int gx = 0; gx < gw; ++gx) {
      const V2 x(gx * kGrid, gy * kGrid);
      const V3 p = plane_point(x, V3::UnitZ(), V3::Zero());
      grid_tray[gy * gw + gx] = shade(tray, V3::UnitZ(), p, true);
      grid_table[gy * gw + gx] = shade(table, V3::UnitZ(), p, true);
    }
  const auto background = [&](int u, int v) {
    const V2 x(u, v);
    const std::vector<V3>& g =
        s.table && (x - s.table_point).dot(s.table_normal) > 0 ? grid_table : grid_tray;
    const int gx = u / kGrid, gy = v / kGrid;
    const double ax = static_cast<double>(u % kGrid) / kGrid, ay = static_cast<double>(v % kGrid) / kGrid;
    return V3((1 - ay) * ((1 - ax) * g[gy * gw + gx] + ax * g[gy * gw + gx + 1]) +
              ay * ((1 - ax) * g[(gy + 1) * gw + gx] + ax * g[(gy + 1) * gw + gx + 1]));
  };
  cv::Mat img(s.height, s.width, CV_32FC3);
  constexpr int kSub = 8;
  for (int v = 0; v < s.height; ++v)
    for (int u = 0; u < s.width; ++u) {
      const V2 x(u, v);
      V3 c = V3::Zero();
      if (boundary.at<std::uint8_t>(v, u)) {
        // coverage of each region by kSub × kSub samples; each region shaded once, at the pixel centre
        // (the table's half-plane is a region boundary too: sampled per sample)
        std::array<int, 2 * 112> count{};
        for (int i = 0; i < kSub; ++i)
          for (int j = 0; j < kSub; ++j) {
            const V2 q = x + V2((j + 0.5) / kSub - 0.5, (i + 0.5) / kSub - 0.5);
            const int table_side = s.table && (q - s.table_point).dot(s.table_normal) > 0 ? 1 : 0;
            ++count[2 * std::min(label_at(q), 111) + table_side];
          }
        for (int l = 0; l < 2 * 112; ++l)
          if (count[l]) {
            V3 col = colour_of(l / 2, x);
            if (l / 2 < 2 && s.table) {  // tray or table, lit or in the cube's shadow
              const V3 p = plane_point(x, V3::UnitZ(), V3::Zero());
              col = shade(l % 2 ? table : tray, V3::UnitZ(), p, l / 2 == 0);
            }
            c += col * count[l];
          }
        c /= kSub * kSub;
      } else {
        const int label = labels.at<std::uint8_t>(v, u);
        c = label == 0 ? background(u, v) : colour_of(label, x);
      }
      img.at<cv::Vec3f>(v, u) = cv::Vec3f(static_cast<float>(255 * c.x()), static_cast<float>(255 * c.y()),
                                          static_cast<float>(255 * c.z()));
    }
  if (s.blur_px.norm() > 0.05)
    cv::filter2D(img, img, -1, centred_line_kernel(s.blur_px), cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  if (s.noise_sigma > 0) {
    cv::Mat noise(img.size(), CV_32FC3);
    cv::RNG rng(s.seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, s.noise_sigma);
    img += noise;
  }
  out.rgb.resize(static_cast<std::size_t>(3) * s.width * s.height);
  cv::Mat dst(s.height, s.width, CV_8UC3, out.rgb.data());
  img.convertTo(dst, CV_8UC3);  // rounds and saturates
  return out;
}

/// Optical frame at dist_m from `target`, its axis tilted by tilt_rad from straight down towards azimuth
/// az_rad, rolled by roll_rad about the axis.
inline Eigen::Isometry3d camera_looking_down(const Eigen::Vector3d& target, double dist_m, double tilt_rad,
                                             double az_rad, double roll_rad) {
  const Eigen::Vector3d from_target(std::sin(tilt_rad) * std::cos(az_rad),
                                    std::sin(tilt_rad) * std::sin(az_rad), std::cos(tilt_rad));
  const Eigen::Vector3d pos = target + dist_m * from_target;
  const Eigen::Vector3d z = (target - pos).normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitY().cross(z);
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX().cross(z);
  x = Eigen::AngleAxisd(roll_rad, z) * x.normalized();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = pos;
  return t;
}

/// A random view of the project's scene: cube anywhere within ±5 cm on the tray at any yaw, camera
/// 0.2–0.4 m away tilted up to 0.25 rad, light elevation 50°–85° at any azimuth, ambient 0.35–0.45,
/// specular 0–0.3 with shininess 16–64; sometimes the table in a corner of the image.
inline LitCubeSpec random_lit_view(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uni(-1.0, 1.0), u01(0.0, 1.0);
  LitCubeSpec s;
  const double yaw = M_PI * uni(rng);
  s.world_T_cube = Eigen::Translation3d(0.05 * uni(rng), 0.05 * uni(rng), 0) *
                   Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d top = s.world_T_cube * Eigen::Vector3d(0, 0, s.height_m);
  s.world_T_cam =
      camera_looking_down(top + Eigen::Vector3d(0.03 * uni(rng), 0.03 * uni(rng), 0), 0.3 + 0.1 * uni(rng),
                          0.25 * u01(rng), M_PI * uni(rng), M_PI * uni(rng));
  const double elev = (50.0 + 35.0 * u01(rng)) * M_PI / 180, az = M_PI * uni(rng);
  s.to_light = Eigen::Vector3d(std::cos(elev) * std::cos(az), std::cos(elev) * std::sin(az), std::sin(elev));
  s.ambient = 0.35 + 0.1 * u01(rng);
  s.diffuse = 1.0 - s.ambient;
  s.specular = 0.3 * u01(rng);
  s.shininess = 16.0 + 48.0 * u01(rng);
  if (u01(rng) < 0.2) {
    s.table = true;
    const double a = M_PI * uni(rng);
    s.table_normal = Eigen::Vector2d(std::cos(a), std::sin(a));
    s.table_point = Eigen::Vector2d(319.5, 239.5) + 260.0 * s.table_normal;
  }
  return s;
}

/// The top face's corners in the image (as render_lit_cube reports them), without drawing anything.
inline std::array<Eigen::Vector2d, 4> top_corners_px(const LitCubeSpec& s) {
  const Eigen::Isometry3d cam_T_world = s.world_T_cam.inverse();
  const double e = s.edge_m / 2;
  const double sx[4] = {-e, e, e, -e}, sy[4] = {-e, -e, e, e};
  std::array<Eigen::Vector2d, 4> out;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d p = cam_T_world * (s.world_T_cube * Eigen::Vector3d(sx[k], sy[k], s.height_m));
    out[k] = Eigen::Vector2d(s.fx * p.x() / p.z() + s.cx, s.fy * p.y() / p.z() + s.cy);
  }
  return out;
}

/// All eight cube corners at least margin_px inside the image.
inline bool cube_inside(const LitCubeSpec& s, double margin_px) {
  const Eigen::Isometry3d cam_T_world = s.world_T_cam.inverse();
  const double e = s.edge_m / 2;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = cam_T_world * (s.world_T_cube * Eigen::Vector3d(k & 1 ? e : -e, k & 2 ? e : -e,
                                                                              k & 4 ? s.height_m : 0));
    const double u = s.fx * p.x() / p.z() + s.cx, v = s.fy * p.y() / p.z() + s.cy;
    if (u < margin_px || v < margin_px || u > s.width - 1 - margin_px || v > s.height - 1 - margin_px)
      return false;
  }
  return true;
}

/// `n` random views (random_lit_view) with the whole cube at least 3 px inside the image; blur: a random
/// direction and a length in [2, 4] px (false = none); noise σ per channel.
inline std::vector<LitCubeSpec> random_views(int n, std::uint64_t seed, double sigma, bool blur) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<LitCubeSpec> out;
  while (static_cast<int>(out.size()) < n) {
    LitCubeSpec s = random_lit_view(rng);
    const double a = 2 * M_PI * u01(rng), len = 2.0 + 2.0 * u01(rng);
    if (!cube_inside(s, 3.0)) continue;
    s.blur_px = blur ? Eigen::Vector2d(len * std::cos(a), len * std::sin(a)) : Eigen::Vector2d::Zero();
    s.noise_sigma = sigma;
    s.seed = seed * 1000 + out.size();
    out.push_back(s);
  }
  return out;
}

// A dark finger: a rectangle of half-sizes (along, across) turned by `angle`, centred at `c`.
inline Poly finger(const Eigen::Vector2d& c, double angle, double half_along, double half_across) {
  const Eigen::Vector2d a(std::cos(angle), std::sin(angle)), b(-a.y(), a.x());
  return {c - half_along * a - half_across * b, c + half_along * a - half_across * b,
          c + half_along * a + half_across * b, c - half_along * a + half_across * b};
}

// The top face's edge k in the image: midpoint, unit direction, outward normal (away from the centre).
struct ImageEdge {
  Eigen::Vector2d mid, dir, out;
  double len;
};
inline ImageEdge image_edge(const LitCubeImage& img, int k) {
  const Eigen::Vector2d a = img.top_px[k], b = img.top_px[(k + 1) % 4];
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& c : img.top_px) centre += 0.25 * c;
  ImageEdge e{0.5 * (a + b), (b - a).normalized(), Eigen::Vector2d::Zero(), (b - a).norm()};
  e.out = Eigen::Vector2d(-e.dir.y(), e.dir.x());
  if ((e.mid - centre).dot(e.out) < 0) e.out = -e.out;
  return e;
}

// A dark finger across a random edge of the top: overlapping it by 3–15 px, 20–36 px wide, 80 px long,
// within ±15 % of the edge's middle, turned by up to ±0.2 rad from the edge's normal.
inline std::vector<Poly> finger_across_an_edge(const LitCubeImage& img, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const ImageEdge e = image_edge(img, static_cast<int>(4 * u01(rng)) % 4);
  const double overlap = 3.0 + 12.0 * u01(rng), half_along = 40.0, half_across = 10.0 + 8.0 * u01(rng);
  const Eigen::Vector2d c = e.mid + (0.3 * u01(rng) - 0.15) * e.len * e.dir + (half_along - overlap) * e.out;
  return {finger(c, std::atan2(e.out.y(), e.out.x()) + 0.4 * (u01(rng) - 0.5), half_along, half_across)};
}

// A dark finger (24–36 px wide, 60 px long, any angle) covering a random corner of the top.
inline std::vector<Poly> finger_over_a_corner(const LitCubeImage& img, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int k = static_cast<int>(4 * u01(rng)) % 4;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& c : img.top_px) centre += 0.25 * c;
  const Eigen::Vector2d out = (img.top_px[k] - centre).normalized();
  const double half = 12.0 + 6.0 * u01(rng);
  const Eigen::Vector2d c = img.top_px[k] + (half * (0.2 + 0.8 * u01(rng))) * out;
  return {finger(c, M_PI * u01(rng), 30.0, half)};
}

}  // namespace vsgrasp::perception::test
