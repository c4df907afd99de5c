// render_lit_bench: ms per frame of the three shading modes — flat, lit, lit with shadows (shadow maps of
// 512², 1024², 2048²) — at 320×240 and 640×480, from the eye-in-hand camera and the overview camera, on
// a 20-primitive scene: World::visual_scene() at the home pose (arm, hand, fingers, table, tray, cube, as
// tests/bench/eye_in_hand_view.h builds it) plus nine objects on the table. RGB only (what the episodes
// read back). Each figure is the median (and the minimum) of 10 interleaved rounds of frames/10 frames,
// in wall time (what a frame costs the episode) and in the process's CPU time (all threads: the main
// thread and llvmpipe's rasteriser threads; the work done, less sensitive to the load of a shared machine).
// Usage: render_lit_bench [frames=200]
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "sim/render/renderer.h"

namespace {

using namespace vsgrasp::render;

Primitive prim(const char* name, Shape shape, Eigen::Vector3d size, Eigen::Vector3d at, Eigen::Vector3f rgb,
               Eigen::Matrix3d rot = Eigen::Matrix3d::Identity()) {
  Primitive p;
  p.name = name;
  p.shape = shape;
  p.size_m = size;
  p.world_T_shape.translation() = at;
  p.world_T_shape.linear() = rot;
  p.rgb = rgb;
  return p;
}

Eigen::Matrix3d about_y(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d about_z(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// World::visual_scene() at the home pose with runs::apply_perception_colours (values copied from it),
// plus clutter on the table.
Scene bench_scene() {
  Scene s;
  const Eigen::Vector3f dark(0.25f, 0.25f, 0.28f), grey(0.7f, 0.7f, 0.72f), orange(0.95f, 0.55f, 0.1f);
  const Eigen::Vector3f finger(0.08f, 0.08f, 0.08f);
  s.primitives.push_back(prim("base_link", Shape::kCylinder, {0.1, 0.1, 0.3}, {0, 0, 0.15}, dark));
  s.primitives.push_back(prim("waist_link", Shape::kBox, {0.24, 0.14, 0.14}, {0.04, 0, 0.37}, grey));
  s.primitives.push_back(prim("upper_arm_link", Shape::kBox, {0.31, 0.08, 0.07}, {0.2084, 0, 0.4884}, orange,
                              about_y(-0.25 * M_PI)));
  s.primitives.push_back(prim("forearm_link", Shape::kBox, {0.24, 0.07, 0.06}, {0.3675, 0, 0.5061}, orange,
                              about_y(0.25 * M_PI)));
  s.primitives.push_back(
      prim("wrist_link", Shape::kBox, {0.07, 0.06, 0.06}, {0.4382, 0, 0.4004}, grey, about_y(0.5 * M_PI)));
  s.primitives.push_back(
      prim("hand_link", Shape::kBox, {0.12, 0.09, 0.04}, {0.4382, 0, 0.3054}, dark, about_y(0.5 * M_PI)));
  s.primitives.push_back(prim("finger_left_link", Shape::kBox, {0.05, 0.01, 0.02}, {0.4382, 0.035, 0.2104},
                              finger, about_y(0.5 * M_PI)));
  s.primitives.push_back(prim("finger_right_link", Shape::kBox, {0.05, 0.01, 0.02}, {0.4382, -0.035, 0.2104},
                              finger, about_y(0.5 * M_PI)));
  s.primitives.push_back(prim("table", Shape::kBox, {0.4, 0.8, 0.1}, {0.45, 0, 0.05}, {0.6f, 0.55f, 0.5f}));
  s.primitives.push_back(
      prim("tray", Shape::kBox, {0.3, 0.3, 0.01}, {0.45, -0.1, 0.105}, {0.35f, 0.4f, 0.6f}));
  Primitive cube = prim("cube", Shape::kBox, {0.05, 0.05, 0.03}, {0.4304, -0.005, 0.125}, {0.8f, 0.15f, 0.1f},
                        about_z(0.3));
  cube.has_top_rgb = true;
  cube.top_rgb = Eigen::Vector3f(0.1f, 0.8f, 0.2f);
  s.primitives.push_back(cube);
  for (int i = 0; i < 9; ++i) {
    const double x = 0.30 + 0.13 * (i % 3), y = 0.12 + 0.11 * (i / 3);
    const Eigen::Vector3f rgb(0.3f + 0.07f * i, 0.5f, 0.8f - 0.06f * i);
    if (i % 2)
      s.primitives.push_back(prim("clutter", Shape::kCylinder, {0.02, 0, 0.06}, {x, y, 0.13}, rgb));
    else
      s.primitives.push_back(
          prim("clutter", Shape::kBox, {0.04, 0.03, 0.05}, {x, y, 0.125}, rgb, about_z(0.4 * i)));
  }
  return s;
}

// the eye-in-hand camera at the home pose (World::frame_pose("camera_optical")), 60° vertical field of view
Camera eye_in_hand(int w, int h) {
  Camera c;
  c.intrinsics = Intrinsics::from_vertical_fov(w, h, M_PI / 3);
  Eigen::Matrix3d r;
  r << 0, 0.819152, -0.573576, 1, 0, 0, 0, -0.573576, -0.819152;
  c.world_T_optical.linear() = r;
  c.world_T_optical.translation() = Eigen::Vector3d(0.5082, 0, 0.2654);
  return c;
}

// runs/episode/camera_rig.cpp's overview camera
Camera overview(int w, int h) {
  const Eigen::Vector3d eye(0.90, 0.60, 0.62), target(0.40, 0.0, 0.20);
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Camera c;
  c.intrinsics = Intrinsics::from_vertical_fov(w, h, M_PI / 3);
  c.world_T_optical.linear() << x, z.cross(x), z;
  c.world_T_optical.translation() = eye;
  return c;
}

struct Mode {
  const char* name;
  LightingMode mode;
  bool shadows;
  int map;
};

double cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(10, std::atoi(argv[1])) : 200, rounds = 10;
  RendererOptions options;
  options.log = [](const std::string& line) { std::printf("%s\n", line.c_str()); };
  auto renderer = Renderer::create(options);
  const Mode modes[] = {{"flat", LightingMode::kFlat, false, 1024},
                        {"lit", LightingMode::kLit, false, 1024},
                        {"lit+shadow 512", LightingMode::kLit, true, 512},
                        {"lit+shadow 1024", LightingMode::kLit, true, 1024},
                        {"lit+shadow 2048", LightingMode::kLit, true, 2048}};
  const int n_modes = sizeof(modes) / sizeof(modes[0]);
  Scene scene = bench_scene();
  std::printf("%zu primitives, %d frames per figure, median of %d interleaved rounds, ms per frame (RGB)\n",
              scene.primitives.size(), frames, rounds);
  std::printf("%-12s %-9s %-5s", "camera", "size", "clock");
  for (const Mode& m : modes) std::printf(" %16s", m.name);
  std::printf("\n%-28s", "");
  for (int m = 0; m < n_modes; ++m) std::printf(" %16s", "median (min)");
  std::printf("\n");
  RenderResult image;
  for (const char* which : {"eye-in-hand", "overview"})
    for (auto [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
      const Camera camera = std::string(which) == "overview" ? overview(w, h) : eye_in_hand(w, h);
      std::vector<std::vector<double>> ms(n_modes), cpu(n_modes);
      for (int r = 0; r <= rounds; ++r)
        for (int m = 0; m < n_modes; ++m) {
          scene.lighting.mode = modes[m].mode;
          scene.lighting.shadows = modes[m].shadows;
          scene.lighting.shadow_map_size = modes[m].map;
          const int n = r == 0 ? 3 : frames / rounds;  // round 0: warm-up (shader variants, buffers)
          const double c0 = cpu_ms();
          const auto t0 = std::chrono::steady_clock::now();
          for (int i = 0; i < n; ++i) renderer->render_into(scene, camera, RenderOutputs::kRgb, image);
          const double t =
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
          if (r > 0) ms[m].push_back(t / n);
          if (r > 0) cpu[m].push_back((cpu_ms() - c0) / n);
        }
      const std::string size = std::to_string(w) + "x" + std::to_string(h);
      for (auto [clock, values] : {std::pair{"wall", &ms}, std::pair{"cpu", &cpu}}) {
        std::printf("%-12s %-9s %-5s", which, size.c_str(), clock);
        for (const std::vector<double>& v : *values)
          std::printf(" %8.3f (%5.3f)", median(v), *std::min_element(v.begin(), v.end()));
        std::printf("\n");
      }
    }
  return 0;
}
