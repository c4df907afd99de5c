// Tiny inline scenes for the corner tests: a table, a tray, a cube with a distinct top face, optional
// dark finger boxes, and cameras looking down at it from 0.2–0.4 m. The analytic corner projection is
// written here from the intrinsics, independent of the renderer's GL matrices.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "perception/image_view.h"
#include "sim/render/renderer.h"

namespace vsgrasp::perception::test {

inline const Eigen::Vector3f kTopRgb(0.1f, 0.8f, 0.2f);
inline const Eigen::Vector3f kBodyRgb(0.8f, 0.15f, 0.1f);
inline const Eigen::Vector3f kTrayRgb(0.35f, 0.4f, 0.6f);
inline const Eigen::Vector3f kTableRgb(0.6f, 0.55f, 0.5f);
inline const Eigen::Vector3f kFingerRgb(0.12f, 0.12f, 0.12f);
inline constexpr double kCubeEdge = 0.05, kCubeHeight = 0.03, kTrayTop = 0.02;

struct CubeScene {
  render::Scene scene;
  Eigen::Isometry3d world_T_cube = Eigen::Isometry3d::Identity();  // cube centre
  /// The top face's corners in the world, counter-clockwise about +z seen from above.
  std::array<Eigen::Vector3d, 4> top_corners_w() const {
    std::array<Eigen::Vector3d, 4> c;
    const double e = kCubeEdge / 2, z = kCubeHeight / 2;
    const double sx[4] = {-e, e, e, -e}, sy[4] = {-e, -e, e, e};
    for (int k = 0; k < 4; ++k) c[k] = world_T_cube * Eigen::Vector3d(sx[k], sy[k], z);
    return c;
  }
};

inline render::Primitive make_box(std::string name, Eigen::Vector3d size, Eigen::Isometry3d pose,
                                  Eigen::Vector3f rgb) {
  render::Primitive p;
  p.name = std::move(name);
  p.size_m = size;
  p.world_T_shape = pose;
  p.rgb = rgb;
  return p;
}

/// Cube on a tray on a table; the cube at (x, y) on the tray turned by yaw about the vertical.
inline CubeScene make_cube_scene(double x, double y, double yaw_rad) {
  CubeScene s;
  s.scene.primitives.push_back(
      make_box("table", {1.0, 1.0, 0.02}, Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.01)), kTableRgb));
  s.scene.primitives.push_back(make_box(
      "tray", {0.3, 0.3, kTrayTop}, Eigen::Isometry3d(Eigen::Translation3d(0, 0, kTrayTop / 2)), kTrayRgb));
  s.world_T_cube = Eigen::Translation3d(x, y, kTrayTop + kCubeHeight / 2) *
                   Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ());
  render::Primitive cube = make_box("cube", {kCubeEdge, kCubeEdge, kCubeHeight}, s.world_T_cube, kBodyRgb);
  cube.has_top_rgb = true;
  cube.top_rgb = kTopRgb;
  s.scene.primitives.push_back(cube);
  return s;
}

/// A dark finger box (10×20×40 mm) whose bottom is at height bottom_z above the point (x, y).
inline void add_finger(CubeScene& s, double x, double y, double bottom_z, double yaw_rad,
                       Eigen::Vector3d size = {0.01, 0.02, 0.04}) {
  s.scene.primitives.push_back(make_box("finger", size,
                                        Eigen::Translation3d(x, y, bottom_z + size.z() / 2) *
                                            Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                                            Eigen::Isometry3d::Identity(),
                                        kFingerRgb));
}

/// Camera at distance dist_m from `target`, its optical axis tilted by tilt_rad from straight down
/// (towards azimuth az_rad), rolled by roll_rad about the optical axis.
inline render::Camera look_at(const Eigen::Vector3d& target, double dist_m, double tilt_rad, double az_rad,
                              double roll_rad, int w = 640, int h = 480, double fov_y_rad = 0.9) {
  render::Camera cam;
  cam.intrinsics = render::Intrinsics::from_vertical_fov(w, h, fov_y_rad);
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
  cam.world_T_optical = Eigen::Translation3d(pos) * Eigen::Quaterniond(r).normalized();
  return cam;
}

/// u = fx x/z + cx, v = fy y/z + cy (docs/design.md §3), written here independently of the renderer.
inline Eigen::Vector2d project_px(const render::Camera& cam, const Eigen::Vector3d& p_w) {
  const Eigen::Vector3d p = cam.world_T_optical.inverse() * p_w;
  const auto& k = cam.intrinsics;
  return {k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy};
}

inline RgbImageView view_of(const render::RenderResult& r) {
  return RgbImageView{r.rgb.data(), r.width, r.height, 0};
}

inline std::unique_ptr<render::Renderer> try_renderer(std::string& why) {
  render::RendererOptions options;
  options.log = [](const std::string&) {};
  try {
    return render::Renderer::create(options);
  } catch (const render::EglError& e) {
    why = e.what();
    return nullptr;
  }
}

/// Adds N(0, sigma²) grey-level noise to every channel, rounded and clamped to [0, 255].
inline std::vector<std::uint8_t> add_noise(const std::vector<std::uint8_t>& rgb, double sigma,
                                           std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<std::uint8_t> out(rgb.size());
  for (std::size_t i = 0; i < rgb.size(); ++i)
    out[i] = static_cast<std::uint8_t>(std::clamp(std::lround(rgb[i] + noise(rng)), 0L, 255L));
  return out;
}

}  // namespace vsgrasp::perception::test
