// Rendered images against independent analytic formulations: silhouette coverage against the convex hull
// of the projected box corners, depth against ray–plane intersection, colours against the shading formula.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "sim/render/projection.h"
#include "sim/render/renderer.h"

namespace vsgrasp::render {
namespace {

std::unique_ptr<Renderer> make_renderer(std::string& why, EglBackend backend = EglBackend::kAuto) {
  RendererOptions options;
  options.egl.backend = backend;
  options.log = [](const std::string&) {};
  try {
    return Renderer::create(options);
  } catch (const EglError& e) {
    why = e.what();
    return nullptr;
  }
}

#define REQUIRE_RENDERER(r)     \
  std::string why_;             \
  auto r = make_renderer(why_); \
  if (!r) GTEST_SKIP() << "EGL cannot start on this machine: " << why_;

// Camera looking down at the origin from height h, tilted and turned.
Camera look_down(int w, int h, double height_m, double tilt_rad, double yaw_rad, Eigen::Vector2d offset) {
  Camera cam;
  cam.intrinsics = Intrinsics::from_vertical_fov(w, h, 0.9);
  // optical z = world −z at zero tilt; x right, y down
  Eigen::Matrix3d down;
  down << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  cam.world_T_optical = Eigen::Translation3d(offset.x(), offset.y(), height_m) *
                        Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitX()) * Eigen::Isometry3d(down);
  return cam;
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(),
            [](auto& a, auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

// Signed distance to a CCW convex polygon's boundary: > 0 inside.
double inside_distance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q) {
  double d = 1e9;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % poly.size()];
    d = std::min(d, cross(b - a, q - a) / (b - a).norm());
  }
  return d;
}

Primitive box(const Eigen::Vector3d& size, const Eigen::Isometry3d& pose, Eigen::Vector3f rgb) {
  Primitive p;
  p.shape = Shape::kBox;
  p.size_m = size;
  p.world_T_shape = pose;
  p.rgb = rgb;
  return p;
}

TEST(Renderer, ReportsDevice) {
  REQUIRE_RENDERER(r);
  EXPECT_FALSE(r->info().gl_vendor.empty());
  EXPECT_FALSE(r->info().gl_renderer.empty());
  EXPECT_NE(r->info().summary().find("GL_RENDERER="), std::string::npos);
}

TEST(Renderer, SilhouetteMatchesAnalyticProjection) {
  REQUIRE_RENDERER(r);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  int covered_total = 0, mismatches = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const Camera cam =
        look_down(320, 240, 0.3, 0.3 * uni(rng), 3.0 * uni(rng), {0.05 * uni(rng), 0.05 * uni(rng)});
    const Eigen::Vector3d size(0.05 + 0.02 * uni(rng), 0.04, 0.03);
    const Eigen::Isometry3d pose = Eigen::Translation3d(0.02 * uni(rng), 0.02 * uni(rng), 0.015) *
                                   Eigen::AngleAxisd(3.0 * uni(rng), Eigen::Vector3d::UnitZ()) *
                                   Eigen::Isometry3d::Identity();
    Scene scene;
    scene.background_rgb = Eigen::Vector3f(0.2f, 0.2f, 0.2f);
    scene.primitives.push_back(box(size, pose, Eigen::Vector3f(1, 1, 1)));
    const RenderResult img = r->render(scene, cam);
    std::vector<Eigen::Vector2d> corners;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d local((c & 1 ? 0.5 : -0.5) * size.x(), (c & 2 ? 0.5 : -0.5) * size.y(),
                                  (c & 4 ? 0.5 : -0.5) * size.z());
      corners.push_back(*project(cam, pose * local));
    }
    // hull in (u, v) with v down is clockwise on screen = CCW in the (u, v) coordinates' own orientation
    const auto hull = convex_hull(corners);
    for (int v = 0; v < img.height; ++v)
      for (int u = 0; u < img.width; ++u) {
        const double d = inside_distance(hull, Eigen::Vector2d(u, v));
        const bool drawn = img.rgb[3 * (v * img.width + u)] > 80;  // box ≥ 0.45·255, background 0.2·255
        covered_total += drawn;
        if (drawn != (d > 0)) {
          ++mismatches;
          EXPECT_LT(std::abs(d), 0.02) << "pixel (" << u << ", " << v << ") is " << d << " px from the edge";
        }
      }
  }
  EXPECT_GT(covered_total, 10000);
  EXPECT_LT(mismatches, 20);
}

TEST(Renderer, DepthAndTopColourMatchAnalytic) {
  REQUIRE_RENDERER(r);
  const Camera cam = look_down(320, 240, 0.35, 0.25, 0.4, {0.01, -0.02});
  Scene scene;
  Primitive cube = box(Eigen::Vector3d(0.06, 0.06, 0.03),
                       Eigen::Translation3d(0, 0, 0.015) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                           Eigen::Isometry3d::Identity(),
                       Eigen::Vector3f(0.8f, 0.2f, 0.1f));
  cube.has_top_rgb = true;
  cube.top_rgb = Eigen::Vector3f(0.1f, 0.7f, 0.2f);
  scene.primitives.push_back(cube);
  const RenderResult img = r->render(scene, cam);
  ASSERT_EQ(img.rgb.size(), 320u * 240 * 3);
  ASSERT_EQ(img.depth_m.size(), 320u * 240);
  // top face: plane z = 0.03; expected colour from the shading rule with normal +z
  const RendererOptions defaults;
  const double lit = defaults.ambient + defaults.diffuse * std::max(0.0, -scene.light_dir.normalized().z());
  int checked = 0;
  const Eigen::Matrix3d K_inv = (Eigen::Matrix3d() << cam.intrinsics.fx, 0, cam.intrinsics.cx, 0,
                                 cam.intrinsics.fy, cam.intrinsics.cy, 0, 0, 1)
                                    .finished()
                                    .inverse();
  for (int v = 0; v < img.height; v += 3)
    for (int u = 0; u < img.width; u += 3) {
      const std::uint8_t* px = &img.rgb[3 * (v * img.width + u)];
      const float depth = img.depth_m[v * img.width + u];
      const bool on_top = std::abs(px[1] - std::lround(255 * 0.7 * lit)) <= 1 && px[0] < 60;
      if (!on_top) continue;
      EXPECT_NEAR(px[0], 255 * 0.1 * lit, 1.0);
      EXPECT_NEAR(px[2], 255 * 0.2 * lit, 1.0);
      // ray through pixel centre (u, v) meets the plane z = 0.03
      const Eigen::Vector3d ray_w = cam.world_T_optical.linear() * (K_inv * Eigen::Vector3d(u, v, 1));
      const Eigen::Vector3d o = cam.world_T_optical.translation();
      const double t = (0.03 - o.z()) / ray_w.z();  // ray_w has optical z = 1, so t is the optical depth
      EXPECT_NEAR(depth, t, 2e-5);
      ++checked;
    }
  EXPECT_GT(checked, 100);
  // background: exact clear colour and zero depth
  EXPECT_EQ(img.rgb[0], std::lround(255 * scene.background_rgb.x()));
  EXPECT_EQ(img.depth_m[0], 0.0f);
}

TEST(Renderer, CylinderSeenAlongItsAxisIsADisc) {
  REQUIRE_RENDERER(r);
  const Camera cam = look_down(320, 240, 0.4, 0, 0, {0, 0});
  Scene scene;
  Primitive c;
  c.shape = Shape::kCylinder;
  c.size_m = Eigen::Vector3d(0.05, 0, 0.02);
  c.rgb = Eigen::Vector3f(1, 1, 1);
  scene.primitives.push_back(c);
  scene.background_rgb = Eigen::Vector3f(0.1f, 0.1f, 0.1f);
  const RenderResult img = r->render(scene, cam);
  const Eigen::Vector2d centre = *project(cam, Eigen::Vector3d(0, 0, 0.01));
  const double radius_px = cam.intrinsics.fx * 0.05 / (0.4 - 0.01);
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u) {
      const double d = (Eigen::Vector2d(u, v) - centre).norm();
      const bool drawn = img.rgb[3 * (v * img.width + u)] > 100;
      if (d < radius_px * std::cos(M_PI / 32) - 0.5) {
        EXPECT_TRUE(drawn) << u << "," << v;
      }
      if (d > radius_px + 0.5) {
        EXPECT_FALSE(drawn) << u << "," << v;
      }
    }
}

TEST(Renderer, ResizeAndRepeatAreDeterministic) {
  REQUIRE_RENDERER(r);
  Scene scene;
  scene.primitives.push_back(
      box(Eigen::Vector3d(0.05, 0.05, 0.05), Eigen::Isometry3d::Identity(), {0.3f, 0.6f, 0.9f}));
  const Camera small = look_down(160, 120, 0.3, 0.2, 0.3, {0, 0});
  const Camera large = look_down(640, 480, 0.3, 0.2, 0.3, {0, 0});
  const RenderResult a = r->render(scene, small);
  const RenderResult b = r->render(scene, large);
  const RenderResult c = r->render(scene, small, RenderOutputs::kRgb);
  EXPECT_EQ(b.width, 640);
  EXPECT_EQ(b.rgb.size(), 640u * 480 * 3);
  EXPECT_EQ(a.rgb, c.rgb);
  EXPECT_TRUE(c.depth_m.empty());
}

TEST(Renderer, TwoRenderersAndForcedBackends) {
  std::string why;
  auto a = make_renderer(why, EglBackend::kDevice);
  if (!a) GTEST_SKIP() << "EGL cannot start on this machine: " << why;
  auto b = make_renderer(why, EglBackend::kSurfaceless);
  ASSERT_TRUE(b) << why;  // Mesa offers both (docs/design.md §6)
  Scene scene;
  scene.primitives.push_back(
      box(Eigen::Vector3d(0.05, 0.05, 0.05), Eigen::Isometry3d::Identity(), {0.3f, 0.6f, 0.9f}));
  const Camera cam = look_down(160, 120, 0.3, 0.2, 0.3, {0, 0});
  const RenderResult ra = a->render(scene, cam);
  const RenderResult rb = b->render(scene, cam);
  const RenderResult ra2 = a->render(scene, cam);
  EXPECT_EQ(ra.rgb, ra2.rgb);
  if (a->info().software && b->info().software) {
    EXPECT_EQ(ra.rgb, rb.rgb);
  }
}

// The fast paths (RGBA readback with the alpha dropped on the CPU, frustum culling) against the driver's
// GL_RGB readback and drawing everything: the same bytes and depths, for primitives inside, straddling and
// just outside each image border and the near plane, at a size whose pixel count is not a multiple of 4.
TEST(Renderer, FastPathsMatchDriverPaths) {
  RendererOptions fast, plain;
  fast.log = plain.log = [](const std::string&) {};
  plain.rgba_readback = false;
  plain.cull_outside_frustum = false;
  std::unique_ptr<Renderer> a, b;
  try {
    a = Renderer::create(fast);
    b = Renderer::create(plain);
  } catch (const EglError& e) {
    GTEST_SKIP() << "EGL cannot start on this machine: " << e.what();
  }
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(-1.0, 1.0), unit(0.0, 1.0);
  for (int trial = 0; trial < 6; ++trial) {
    const Camera cam = look_down(161, 119, 0.3, 0.3 * uni(rng), 3.0 * uni(rng), {0.0, 0.0});
    Scene scene;
    for (int i = 0; i < 40; ++i) {
      Primitive p =
          box(Eigen::Vector3d(0.01 + 0.04 * unit(rng), 0.01 + 0.04 * unit(rng), 0.01 + 0.04 * unit(rng)),
              Eigen::Translation3d(0.3 * uni(rng), 0.3 * uni(rng), 0.32 * unit(rng)) *
                  Eigen::AngleAxisd(3.0 * uni(rng), Eigen::Vector3d(uni(rng), uni(rng), 1).normalized()) *
                  Eigen::Isometry3d::Identity(),
              Eigen::Vector3f(unit(rng), unit(rng), unit(rng)));
      if (i % 3 == 0) {
        p.shape = Shape::kCylinder;
        p.size_m.y() = 0;
      }
      scene.primitives.push_back(p);
    }
    for (RenderOutputs outputs : {RenderOutputs::kRgb, RenderOutputs::kRgbAndDepth}) {
      const RenderResult ra = a->render(scene, cam, outputs);
      const RenderResult rb = b->render(scene, cam, outputs);
      ASSERT_EQ(ra.rgb.size(), 161u * 119 * 3);
      EXPECT_TRUE(ra.rgb == rb.rgb) << "trial " << trial;
      EXPECT_TRUE(ra.depth_m == rb.depth_m) << "trial " << trial;
    }
  }
}

TEST(Renderer, RejectsBadInput) {
  REQUIRE_RENDERER(r);
  Scene scene;
  scene.primitives.push_back(box(Eigen::Vector3d(0.05, 0, 0.05), Eigen::Isometry3d::Identity(), {1, 1, 1}));
  const Camera cam = look_down(160, 120, 0.3, 0, 0, {0, 0});
  EXPECT_THROW(r->render(scene, cam), std::invalid_argument);
  Camera bad = cam;
  bad.intrinsics.width = 0;
  EXPECT_THROW(r->render(Scene{}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace vsgrasp::render
