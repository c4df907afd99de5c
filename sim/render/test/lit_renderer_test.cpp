// The lit mode against the shading formula of scene.h evaluated independently per pixel: uniform lit
// faces (no shadow acne), shadows where a ray to the light meets an occluder, the Blinn-Phong highlight
// at the mirror point, the point light's fall-off with angle; the flat mode unchanged by Lighting; the
// shadow fit and the validation without GL.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "sim/render/lighting.h"
#include "sim/render/projection.h"
#include "sim/render/renderer.h"

namespace vsgrasp::render {
namespace {

std::unique_ptr<Renderer> make_renderer(std::string& why, bool cull = true) {
  RendererOptions options;
  options.log = [](const std::string&) {};
  options.cull_outside_frustum = cull;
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

// Camera at `eye` looking at `target`, image x along (forward × world z), 0.9 rad vertical field of view.
Camera look_at(int w, int h, const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  Camera cam;
  cam.intrinsics = Intrinsics::from_vertical_fov(w, h, 0.9);
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  x = x.norm() > 1e-6 ? x.normalized() : Eigen::Vector3d::UnitX();
  cam.world_T_optical.linear() << x, z.cross(x), z;
  cam.world_T_optical.translation() = eye;
  return cam;
}

Primitive box(const Eigen::Vector3d& size, const Eigen::Vector3d& at, Eigen::Vector3f rgb, double yaw = 0) {
  Primitive p;
  p.shape = Shape::kBox;
  p.size_m = size;
  p.world_T_shape = Eigen::Translation3d(at) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  p.rgb = rgb;
  return p;
}

// A floor slab whose top face is the plane z = 0.
Primitive floor_slab(Eigen::Vector3f rgb, double size_m = 0.8) {
  return box(Eigen::Vector3d(size_m, size_m, 0.02), Eigen::Vector3d(0, 0, -0.01), rgb);
}

Scene lit_scene(const Eigen::Vector3d& light_dir) {
  Scene s;
  s.light_dir = light_dir.normalized();
  s.lighting.mode = LightingMode::kLit;
  return s;
}

// Channel c of pixel (u, v).
int at(const RenderResult& img, int u, int v, int c) { return img.rgb[3 * (v * img.width + u) + c]; }

// Channel 0 of the pixel nearest to the projection of world point p.
int at_point(const RenderResult& img, const Camera& cam, const Eigen::Vector3d& p, int c = 0) {
  const Eigen::Vector2d uv = *project(cam, p);
  return at(img, static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y())), c);
}

// 255 · value, what an 8-bit channel should hold.
double grey(double value) { return 255.0 * std::clamp(value, 0.0, 1.0); }

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Pixels at least `inset_px` inside the projection of a convex planar polygon (world corners in order).
std::vector<std::pair<int, int>> pixels_inside(const Camera& cam, const std::vector<Eigen::Vector3d>& corners,
                                               double inset_px) {
  std::vector<Eigen::Vector2d> poly;
  for (const Eigen::Vector3d& c : corners) poly.push_back(*project(cam, c));
  double area = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) area += cross2(poly[i], poly[(i + 1) % poly.size()]);
  if (area < 0) std::reverse(poly.begin(), poly.end());
  std::vector<std::pair<int, int>> out;
  for (int v = 0; v < cam.intrinsics.height; ++v)
    for (int u = 0; u < cam.intrinsics.width; ++u) {
      double d = 1e9;
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % poly.size()];
        d = std::min(d, cross2(b - a, Eigen::Vector2d(u, v) - a) / (b - a).norm());
      }
      if (d > inset_px) out.emplace_back(u, v);
    }
  return out;
}

struct Stats {
  double mean = 0, std = 0;
  int min = 255, max = 0;
};

Stats channel_stats(const RenderResult& img, const std::vector<std::pair<int, int>>& px, int c) {
  Stats s;
  double sum = 0, sum2 = 0;
  for (auto [u, v] : px) {
    const int x = at(img, u, v, c);
    sum += x;
    sum2 += double(x) * x;
    s.min = std::min(s.min, x);
    s.max = std::max(s.max, x);
  }
  s.mean = sum / px.size();
  s.std = std::sqrt(std::max(0.0, sum2 / px.size() - s.mean * s.mean));
  return s;
}

// Corners of face (axis, sign) of an axis-aligned box of size `size` centred at `c`, in order.
std::vector<Eigen::Vector3d> face(const Eigen::Vector3d& c, const Eigen::Vector3d& size, int axis, int sign) {
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  std::vector<Eigen::Vector3d> out;
  for (auto [su, sw] : {std::pair{-1, -1}, std::pair{1, -1}, std::pair{1, 1}, std::pair{-1, 1}}) {
    Eigen::Vector3d p = c;
    p[axis] += 0.5 * sign * size[axis];
    p[u] += 0.5 * su * size[u];
    p[w] += 0.5 * sw * size[w];
    out.push_back(p);
  }
  return out;
}

TEST(LitRenderer, FlatModeIgnoresLighting) {
  REQUIRE_RENDERER(r);
  Scene plain;
  plain.primitives.push_back(floor_slab({0.6f, 0.55f, 0.5f}));
  Primitive cube = box({0.05, 0.05, 0.03}, {0.01, 0.0, 0.015}, {0.8f, 0.15f, 0.1f}, 0.3);
  cube.has_top_rgb = true;
  cube.top_rgb = Eigen::Vector3f(0.1f, 0.8f, 0.2f);
  plain.primitives.push_back(cube);
  Primitive cyl;
  cyl.shape = Shape::kCylinder;
  cyl.size_m = Eigen::Vector3d(0.02, 0, 0.1);
  cyl.world_T_shape =
      Eigen::Translation3d(-0.06, 0.04, 0.05) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX());
  plain.primitives.push_back(cyl);
  plain.primitives.push_back(box({0.02, 0.02, 0.02}, {0.0, 0.0, 0.15}, {0.2f, 0.2f, 0.25f}));
  // every lit-only field away from its default, mode still flat
  Scene tweaked = plain;
  tweaked.lighting.type = LightType::kPoint;
  tweaked.lighting.position_m = Eigen::Vector3d(0.1, 0.2, 0.5);
  tweaked.lighting.intensity = 2.0f;
  tweaked.lighting.ambient = 0.1f;
  tweaked.lighting.diffuse = 0.2f;
  tweaked.lighting.specular = 1.0f;
  tweaked.lighting.shininess = 5.0f;
  tweaked.lighting.shadows = true;
  tweaked.lighting.shadow_map_size = 64;
  tweaked.lighting.shadow_bias_m = 0.01f;
  tweaked.lighting.shadow_slope_bias = 7.0f;
  for (Primitive& p : tweaked.primitives) p.specular = 0.0f;
  Scene explicit_default = plain;
  explicit_default.lighting = Lighting{};
  explicit_default.lighting.mode = LightingMode::kFlat;
  const Camera cam = look_at(320, 240, {0.15, -0.2, 0.3}, {0, 0, 0.02});
  const RenderResult a = r->render(plain, cam), b = r->render(tweaked, cam),
                     c = r->render(explicit_default, cam);
  EXPECT_TRUE(a.rgb == b.rgb);
  EXPECT_TRUE(a.depth_m == b.depth_m);
  EXPECT_TRUE(a.rgb == c.rgb);
  // a lit render with shadows in between leaves no GL state behind that the flat pass would see
  Scene shaded = plain;
  shaded.lighting.mode = LightingMode::kLit;
  shaded.lighting.specular = 0.5f;
  const RenderResult d = r->render(shaded, cam), e = r->render(plain, cam);
  EXPECT_FALSE(d.rgb == a.rgb);
  EXPECT_TRUE(e.rgb == a.rgb);
  EXPECT_TRUE(e.depth_m == a.depth_m);
  // and still today's per-vertex shading: the cube's top face is top_rgb · (ambient + diffuse · n·l)
  const RendererOptions defaults;
  const double lit = defaults.ambient + defaults.diffuse * std::max(0.0, -plain.light_dir.normalized().z());
  const Eigen::Vector3d top_centre = cube.world_T_shape * Eigen::Vector3d(0, 0, 0.015);
  for (int ch = 0; ch < 3; ++ch)
    EXPECT_NEAR(at_point(a, cam, top_centre, ch), grey(cube.top_rgb[ch] * lit), 1.0);
}

// A box on a floor, lit from above at several angles: its top face, its visible sides and the
// unshadowed floor are each exactly one colour (no acne, no banding) at the value of the formula, and
// the top is brighter than every visible side.
TEST(LitRenderer, TopFaceUniformAndBrighterThanSides) {
  REQUIRE_RENDERER(r);
  const Eigen::Vector3d size(0.06, 0.06, 0.03), centre(0, 0, 0.015);
  const Eigen::Vector3f rgb(0.6f, 0.6f, 0.6f), floor_rgb(0.35f, 0.4f, 0.6f);
  const Camera cam = look_at(320, 240, {0.12, -0.16, 0.22}, {0, 0, 0.01});
  for (const Eigen::Vector3d& light_dir : {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0.15, 0.1, -1),
                                           Eigen::Vector3d(-0.3, -0.2, -1), Eigen::Vector3d(0.7, -0.5, -1)}) {
    SCOPED_TRACE("light_dir " + std::to_string(light_dir.x()) + " " + std::to_string(light_dir.y()));
    Scene scene = lit_scene(light_dir);
    scene.primitives.push_back(floor_slab(floor_rgb));
    scene.primitives.push_back(box(size, centre, rgb));
    const RenderResult img = r->render(scene, cam);
    const Lighting& l = scene.lighting;
    const Eigen::Vector3d to_light = -scene.light_dir;
    const auto top = pixels_inside(cam, face(centre, size, 2, 1), 1.5);
    ASSERT_GT(top.size(), 1000u);
    for (int c = 0; c < 3; ++c) {
      const Stats s = channel_stats(img, top, c);
      EXPECT_LE(s.std, 1.0) << "channel " << c;
      EXPECT_LE(s.max - s.min, 1) << "channel " << c;
      EXPECT_NEAR(s.mean, grey(rgb[c] * (l.ambient + l.diffuse * to_light.z())), 1.0) << "channel " << c;
    }
    const double top_mean = channel_stats(img, top, 0).mean;
    for (int axis = 0; axis < 2; ++axis)
      for (int sign : {-1, 1}) {
        Eigen::Vector3d n = Eigen::Vector3d::Zero();
        n[axis] = sign;
        if (n.dot(cam.world_T_optical.translation() - centre) <= 0.5 * size[axis]) continue;  // not seen
        const auto side = pixels_inside(cam, face(centre, size, axis, sign), 1.5);
        if (side.size() < 50) continue;
        const Stats s = channel_stats(img, side, 0);
        EXPECT_GT(top_mean, s.mean + 20) << "side " << axis << "," << sign;
        EXPECT_LE(s.max - s.min, 1) << "side " << axis << "," << sign;
        EXPECT_NEAR(s.mean, grey(rgb[0] * (l.ambient + l.diffuse * std::max(0.0, n.dot(to_light)))), 1.0)
            << "side " << axis << "," << sign;
      }
    // floor beyond the box and its shadow: one exact colour
    const Eigen::Vector3d ground_of_light = -light_dir.normalized() / -light_dir.normalized().z();
    int checked = 0;
    for (double x = -0.12; x <= 0.12; x += 0.01)
      for (double y = -0.12; y <= 0.12; y += 0.01) {
        const Eigen::Vector3d p(x, y, 0);
        // clear of the box's footprint and of its shadow (the footprint swept towards −light by its height)
        bool clear = true;
        for (double t = 0; t <= 0.03 + 1e-9 && clear; t += 0.0025) {
          const Eigen::Vector3d q = p + t * ground_of_light;  // up the ray towards the light
          clear = std::abs(q.x()) > 0.03 + 0.006 || std::abs(q.y()) > 0.03 + 0.006;
        }
        const std::optional<Eigen::Vector2d> uv = project(cam, p);
        if (!clear || !uv || !in_image(cam.intrinsics, *uv, 2.0)) continue;
        // not hidden behind the box from the camera
        if (std::abs(img.depth_m[std::lround(uv->y()) * img.width + std::lround(uv->x())] -
                     (cam.world_T_optical.inverse() * p).z()) > 1e-3)
          continue;
        EXPECT_NEAR(at_point(img, cam, p), grey(floor_rgb[0] * (l.ambient + l.diffuse * to_light.z())), 1.0)
            << "floor at " << x << ", " << y;
        ++checked;
      }
    EXPECT_GT(checked, 100);
  }
}

// A tall box and a light from the side: the floor where the box blocks the light is ambient only, the
// floor in the open ambient + diffuse; without shadows both are lit.
TEST(LitRenderer, ShadowDarkensFloorBehindBox) {
  REQUIRE_RENDERER(r);
  const Eigen::Vector3f floor_rgb(0.5f, 0.5f, 0.5f);
  Scene scene = lit_scene(Eigen::Vector3d(0.5, 0.3, -1));
  scene.primitives.push_back(floor_slab(floor_rgb));
  scene.primitives.push_back(box({0.04, 0.04, 0.12}, {0, 0, 0.06}, {0.7f, 0.3f, 0.2f}));
  const Camera cam = look_at(320, 240, {0.1, 0.06, 0.4}, {0.0, 0.0, 0.0});
  const Eigen::Vector3d d = scene.light_dir;
  const Eigen::Vector3d shadowed = Eigen::Vector3d(0, 0, 0.06) + (0.06 / -d.z()) * d;  // box centre → floor
  const Eigen::Vector3d open(-0.08, -0.08, 0);
  const Lighting& l = scene.lighting;
  const double lit_value = grey(floor_rgb[0] * (l.ambient + l.diffuse * -d.z()));
  const double shadow_value = grey(floor_rgb[0] * l.ambient);
  const RenderResult with = r->render(scene, cam);
  EXPECT_NEAR(at_point(with, cam, shadowed), shadow_value, 1.0);
  EXPECT_NEAR(at_point(with, cam, open), lit_value, 1.0);
  // the shadow's far end, the top face's shadow (a 4 cm square about top_shadow): 1 cm before it and
  // 1 cm beyond its corner, along the light's horizontal direction
  const Eigen::Vector3d top_shadow = Eigen::Vector3d(0, 0, 0.12) + (0.12 / -d.z()) * d;
  const Eigen::Vector3d along = Eigen::Vector3d(d.x(), d.y(), 0).normalized();
  EXPECT_NEAR(at_point(with, cam, top_shadow - 0.01 * along), shadow_value, 1.0);
  EXPECT_NEAR(at_point(with, cam, top_shadow + 0.039 * along), lit_value, 1.0);
  scene.lighting.shadows = false;
  const RenderResult without = r->render(scene, cam);
  EXPECT_NEAR(at_point(without, cam, shadowed), lit_value, 1.0);
  EXPECT_NEAR(at_point(without, cam, open), lit_value, 1.0);
}

// On a floor, the highlight peaks where the half vector meets the normal (the mirror point of the light
// for the camera): there n·h = 1 and the colour gains intensity · specular · Primitive::specular.
TEST(LitRenderer, SpecularHighlightAtMirrorPoint) {
  REQUIRE_RENDERER(r);
  const Eigen::Vector3f floor_rgb(0.3f, 0.3f, 0.3f);
  Scene scene = lit_scene(Eigen::Vector3d(-0.3, 0.1, -1));
  scene.lighting.specular = 0.5f;
  scene.lighting.shininess = 200.0f;
  scene.primitives.push_back(floor_slab(floor_rgb));
  const Eigen::Vector3d eye(-0.05, 0.02, 0.3);
  const Camera cam = look_at(320, 240, eye, {0.05, 0, 0});
  const Eigen::Vector3d d = scene.light_dir, reflected(d.x(), d.y(), -d.z());
  const Eigen::Vector3d mirror = eye - (eye.z() / reflected.z()) * reflected;  // on z = 0
  const Lighting& l = scene.lighting;
  const double diffuse_only = floor_rgb[0] * (l.ambient + l.diffuse * -d.z());
  const RenderResult img = r->render(scene, cam);
  EXPECT_NEAR(at_point(img, cam, mirror), grey(diffuse_only + l.specular), 2.0);
  // away from the mirror point the lobe has fallen off: n·h = cos(half the angle between the reflected
  // ray and the direction to the camera)
  const Eigen::Vector3d away = mirror + Eigen::Vector3d(0.08, 0.05, 0);
  const Eigen::Vector3d h = (-d + (eye - away).normalized()).normalized();
  EXPECT_NEAR(at_point(img, cam, away), grey(diffuse_only + l.specular * std::pow(h.z(), l.shininess)), 1.5);
  EXPECT_LT(at_point(img, cam, away), grey(diffuse_only) + 0.5 * grey(l.specular));
  // matte primitive, or no intensity: no highlight
  scene.primitives[0].specular = 0.0f;
  EXPECT_NEAR(at_point(r->render(scene, cam), cam, mirror), grey(diffuse_only), 1.0);
  scene.primitives[0].specular = 1.0f;
  scene.lighting.intensity = 0.0f;
  EXPECT_NEAR(at_point(r->render(scene, cam), cam, mirror), grey(floor_rgb[0] * l.ambient), 1.0);
}

// A point light over a floor: n·l falls off with the angle to the light; a box between the light and
// the floor shadows the floor point on the ray from the light through the box.
TEST(LitRenderer, PointLightFallOffAndShadow) {
  REQUIRE_RENDERER(r);
  const Eigen::Vector3f floor_rgb(0.6f, 0.6f, 0.6f);
  Scene scene = lit_scene(Eigen::Vector3d(0, 0, -1));
  scene.lighting.type = LightType::kPoint;
  scene.lighting.position_m = Eigen::Vector3d(0, 0, 0.3);
  scene.primitives.push_back(floor_slab(floor_rgb));
  scene.primitives.push_back(box({0.02, 0.02, 0.02}, {0.05, 0, 0.15}, {0.9f, 0.9f, 0.2f}));
  const Camera cam = look_at(320, 240, {-0.1, 0, 0.4}, {0.05, 0, 0});
  const Lighting& l = scene.lighting;
  const auto expected = [&](const Eigen::Vector3d& p, bool in_shadow) {
    const double ndl = (l.position_m - p).normalized().z();
    return grey(floor_rgb[0] * (l.ambient + (in_shadow ? 0.0 : l.diffuse * ndl)));
  };
  const RenderResult img = r->render(scene, cam);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-0.1, 0.05, 0),
                                   Eigen::Vector3d(0.15, -0.12, 0), Eigen::Vector3d(-0.05, -0.15, 0)})
    EXPECT_NEAR(at_point(img, cam, p), expected(p, false), 1.0) << p.transpose();
  const Eigen::Vector3d shadowed(0.1, 0, 0);  // light (0, 0, 0.3) → box centre (0.05, 0, 0.15) → floor
  EXPECT_NEAR(at_point(img, cam, shadowed), expected(shadowed, true), 1.0);
  scene.lighting.shadows = false;
  EXPECT_NEAR(at_point(r->render(scene, cam), cam, shadowed), expected(shadowed, false), 1.0);
}

// Lit images repeat exactly, and frustum culling still never changes them (the shadow fit does not
// depend on it).
TEST(LitRenderer, DeterministicAndCullingInvariant) {
  std::string why;
  auto a = make_renderer(why, true), b = make_renderer(why, false);
  if (!a || !b) GTEST_SKIP() << "EGL cannot start on this machine: " << why;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0), unit(0.0, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    Scene scene = lit_scene(Eigen::Vector3d(0.4 * uni(rng), 0.4 * uni(rng), -1));
    scene.lighting.specular = 0.3f;
    if (trial == 3) scene.lighting.type = LightType::kPoint;
    scene.primitives.push_back(floor_slab({0.5f, 0.5f, 0.5f}, 1.2));
    for (int i = 0; i < 25; ++i) {
      Primitive p =
          box(Eigen::Vector3d(0.01 + 0.04 * unit(rng), 0.01 + 0.04 * unit(rng), 0.01 + 0.04 * unit(rng)),
              Eigen::Vector3d(0.4 * uni(rng), 0.4 * uni(rng), 0.3 * unit(rng)),
              Eigen::Vector3f(unit(rng), unit(rng), unit(rng)), 3.0 * uni(rng));
      if (i % 3 == 0) {
        p.shape = Shape::kCylinder;
        p.size_m.y() = 0;
      }
      scene.primitives.push_back(p);
    }
    const Camera cam = look_at(161, 119, {0.2 * uni(rng), 0.2 * uni(rng), 0.35}, {0, 0, 0});
    const RenderResult ra = a->render(scene, cam), ra2 = a->render(scene, cam), rb = b->render(scene, cam);
    EXPECT_TRUE(ra.rgb == ra2.rgb) << "trial " << trial;
    EXPECT_TRUE(ra.rgb == rb.rgb) << "trial " << trial;
    EXPECT_TRUE(ra.depth_m == rb.depth_m) << "trial " << trial;
  }
}

TEST(Lighting, RejectsBadValuesNamingTheField) {
  const auto expect_rejected = [](const Scene& scene, const std::string& field) {
    try {
      check_lighting(scene);
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(field), std::string::npos) << what;
      EXPECT_NE(what.find("expected"), std::string::npos) << what;
    }
  };
  Scene good;
  good.primitives.push_back(box({0.1, 0.1, 0.1}, {0, 0, 0}, {1, 1, 1}));
  EXPECT_NO_THROW(check_lighting(good));
  const double nan = std::nan(""), inf = INFINITY;
  for (const Eigen::Vector3d& d :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(nan, 0, -1), Eigen::Vector3d(0, inf, -1)}) {
    Scene s = good;
    s.light_dir = d;
    expect_rejected(s, "light_dir");
  }
  const auto with = [&](auto change) {
    Scene s = good;
    s.lighting.mode = LightingMode::kLit;
    change(s.lighting);
    return s;
  };
  expect_rejected(with([](Lighting& l) { l.intensity = -0.5f; }), "lighting.intensity");
  expect_rejected(with([](Lighting& l) { l.ambient = -0.01f; }), "lighting.ambient");
  expect_rejected(with([&](Lighting& l) { l.diffuse = static_cast<float>(nan); }), "lighting.diffuse");
  expect_rejected(with([](Lighting& l) { l.specular = -1.0f; }), "lighting.specular");
  expect_rejected(with([](Lighting& l) { l.shininess = 0.5f; }), "lighting.shininess");
  expect_rejected(with([](Lighting& l) { l.shadow_map_size = 63; }), "lighting.shadow_map_size");
  expect_rejected(with([](Lighting& l) { l.shadow_map_size = 8193; }), "lighting.shadow_map_size");
  expect_rejected(with([](Lighting& l) { l.shadow_bias_m = -1e-4f; }), "lighting.shadow_bias_m");
  expect_rejected(with([](Lighting& l) { l.shadow_slope_bias = -1.0f; }), "lighting.shadow_slope_bias");
  expect_rejected(with([&](Lighting& l) { l.position_m.x() = inf; }), "lighting.position_m");
  Scene matte = good;
  matte.primitives[0].name = "cube";
  matte.primitives[0].specular = -1.0f;
  expect_rejected(matte, "primitives['cube'].specular");
  for (int size : {64, 8192})
    EXPECT_NO_THROW(check_lighting(with([&](Lighting& l) { l.shadow_map_size = size; })));
  EXPECT_NO_THROW(check_lighting(with([](Lighting& l) { l.intensity = l.ambient = l.diffuse = 0.0f; })));
}

TEST(LitRenderer, RenderRejectsBadLighting) {
  REQUIRE_RENDERER(r);
  Scene scene;
  scene.primitives.push_back(box({0.05, 0.05, 0.05}, {0, 0, 0}, {1, 1, 1}));
  const Camera cam = look_at(64, 48, {0, -0.1, 0.3}, {0, 0, 0});
  scene.light_dir = Eigen::Vector3d::Zero();
  EXPECT_THROW(r->render(scene, cam), std::invalid_argument);  // flat mode too
  scene.light_dir = Eigen::Vector3d(0, 0, -1);
  scene.lighting.mode = LightingMode::kLit;
  scene.lighting.shadow_map_size = 10;
  EXPECT_THROW(r->render(scene, cam), std::invalid_argument);
  scene.lighting.shadow_map_size = 256;
  EXPECT_NO_THROW(r->render(scene, cam));
}

// The fitted light view: only boxes that may shadow something seen are casters (not the slab under a box
// resting on it); what is seen of a shadowed receiver maps into the texture; the texel grid stays put in
// the world when the camera moves a little.
TEST(ShadowFit, CastersRegionAndStableTexelGrid) {
  Scene scene = lit_scene(Eigen::Vector3d(0.3, 0.2, -1));
  scene.primitives.push_back(floor_slab({0.5f, 0.5f, 0.5f}));
  scene.primitives.push_back(box({0.05, 0.05, 0.03}, {0, 0, 0.015}, {1, 0, 0}, 0.3));
  const Camera cam = look_at(320, 240, {0.1, -0.15, 0.3}, {0, 0, 0});
  const ShadowView view = fit_shadow_view(scene, cam, 1024);
  ASSERT_FALSE(view.empty);
  EXPECT_EQ(view.casters, std::vector<std::size_t>{1});  // the box; the slab shadows nothing seen
  // a floor point in the box's shadow (its ray to the light enters the box at 28 mm) maps inside the
  // texture, at a depth behind the box's
  const Eigen::Vector3d d = scene.light_dir.normalized();
  const Eigen::Vector3d p(0.03, 0.018, 0), occluder = p - (0.028 / -d.z()) * d;
  const Eigen::Vector4d t = view.texture_T_world * p.homogeneous();
  const Eigen::Vector4d t_occluder = view.texture_T_world * occluder.homogeneous();
  EXPECT_GT(t.x(), 0.0);
  EXPECT_LT(t.x(), 1.0);
  EXPECT_GT(t.y(), 0.0);
  EXPECT_LT(t.y(), 1.0);
  EXPECT_GT(t.z(), t_occluder.z() + 0.01);
  EXPECT_GT(t_occluder.z(), 0.0);
  EXPECT_LE(t.z(), 1.0);
  // a 1 mm move: the same texel size, an offset of whole texels
  Camera moved = cam;
  moved.world_T_optical.translation() += Eigen::Vector3d(0.001, 0.0005, 0);
  const ShadowView view2 = fit_shadow_view(scene, moved, 1024);
  EXPECT_DOUBLE_EQ(view2.texel_m, view.texel_m);
  const double shift_texels = (view2.texture_T_world(0, 3) - view.texture_T_world(0, 3)) * 1024;
  EXPECT_NEAR(shift_texels, std::round(shift_texels), 1e-6);
  // alone, the box shadows nothing the camera sees: no shadow pass at all
  Scene alone = scene;
  alone.primitives.erase(alone.primitives.begin());
  EXPECT_TRUE(fit_shadow_view(alone, cam, 1024).empty);
}

}  // namespace
}  // namespace vsgrasp::render
