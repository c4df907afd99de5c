// bench_render: ms per frame for render + readback of a typical scene (15 primitives) at 320×240 and
// 640×480, beside the floor — a minimal GL program on the renderer's EGL path that only clears and reads
// back an FBO of the same size (raw_gl_floor.h) — and ms per 640×480 frame for corner extraction.
// bench_all measures the real eye-in-hand scene against the floor that draws its triangles.
// Usage: bench_render [frames=200]. Each figure is the median over 10 interleaved rounds of frames/10
// frames (the machine is shared; interleaving keeps load swings out of the ratios). "old" is the renderer
// with RendererOptions{rgba_readback = false, cull_outside_frustum = false}, "new" its defaults.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "perception/corner_detector.h"
#include "sim/render/renderer.h"
#include "tests/bench/bench_timer.h"
#include "tests/bench/raw_gl_floor.h"

namespace {

using namespace vsgrasp;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0, int n) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / n;
}

render::Primitive prim(render::Shape shape, Eigen::Vector3d size, Eigen::Isometry3d pose,
                       Eigen::Vector3f rgb) {
  render::Primitive p;
  p.shape = shape;
  p.size_m = size;
  p.world_T_shape = pose;
  p.rgb = rgb;
  return p;
}

Eigen::Isometry3d at(double x, double y, double z, double yaw = 0) {
  return Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::Isometry3d::Identity();
}

// A typical frame: table, tray, cube with its top face, a 5-link arm of boxes and cylinders, hand, fingers.
render::Scene typical_scene() {
  using render::Shape;
  render::Scene s;
  const Eigen::Vector3f grey(0.7f, 0.7f, 0.72f), orange(0.9f, 0.5f, 0.1f), dark(0.12f, 0.12f, 0.12f);
  s.primitives.push_back(prim(Shape::kBox, {1.2, 1.2, 0.02}, at(0, 0, -0.01), {0.6f, 0.55f, 0.5f}));
  s.primitives.push_back(prim(Shape::kBox, {0.3, 0.3, 0.02}, at(0.35, 0, 0.01), {0.35f, 0.4f, 0.6f}));
  render::Primitive cube =
      prim(Shape::kBox, {0.05, 0.05, 0.03}, at(0.36, 0.01, 0.035, 0.4), {0.8f, 0.15f, 0.1f});
  cube.has_top_rgb = true;
  cube.top_rgb = Eigen::Vector3f(0.1f, 0.8f, 0.2f);
  s.primitives.push_back(cube);
  s.primitives.push_back(prim(Shape::kCylinder, {0.09, 0, 0.3}, at(0, 0, 0.15), grey));
  s.primitives.push_back(prim(Shape::kCylinder, {0.06, 0, 0.12}, at(0, 0, 0.36), orange));
  s.primitives.push_back(prim(Shape::kBox, {0.25, 0.06, 0.06}, at(0.1, 0, 0.45), orange));
  s.primitives.push_back(prim(Shape::kCylinder, {0.04, 0, 0.08}, at(0.22, 0, 0.45), grey));
  s.primitives.push_back(prim(Shape::kBox, {0.05, 0.05, 0.2}, at(0.3, 0, 0.38), orange));
  s.primitives.push_back(prim(Shape::kCylinder, {0.03, 0, 0.06}, at(0.33, 0, 0.3), grey));
  s.primitives.push_back(prim(Shape::kBox, {0.04, 0.04, 0.07}, at(0.35, 0, 0.25), grey));
  s.primitives.push_back(prim(Shape::kBox, {0.08, 0.1, 0.02}, at(0.36, 0, 0.22), grey));
  s.primitives.push_back(prim(Shape::kBox, {0.01, 0.02, 0.05}, at(0.36, 0.04, 0.185), dark));
  s.primitives.push_back(prim(Shape::kBox, {0.01, 0.02, 0.05}, at(0.36, -0.04, 0.185), dark));
  s.primitives.push_back(prim(Shape::kBox, {0.03, 0.02, 0.02}, at(0.33, 0, 0.22), {0.2f, 0.2f, 0.25f}));
  s.primitives.push_back(prim(Shape::kBox, {0.1, 0.1, 0.1}, at(-0.05, -0.1, 0.05), grey));
  return s;
}

render::Camera eye_in_hand(int w, int h) {
  render::Camera c;
  c.intrinsics = render::Intrinsics::from_vertical_fov(w, h, 0.9);
  Eigen::Matrix3d down;
  down << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  c.world_T_optical = Eigen::Translation3d(0.36, 0.0, 0.205) *
                      Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) * Eigen::Isometry3d(down);
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 200;
  const int rounds = 10, block = std::max(1, frames / rounds);
  // "before": the renderer as it was (driver-converted GL_RGB readback, no frustum culling);
  // "after": the defaults. Both in this process, measured in interleaved rounds.
  std::unique_ptr<render::Renderer> before, after;
  try {
    render::RendererOptions legacy;
    legacy.rgba_readback = false;
    legacy.cull_outside_frustum = false;
    legacy.log = [](const std::string&) {};
    before = render::Renderer::create(legacy);
    after = render::Renderer::create();
  } catch (const render::EglError& e) {
    std::fprintf(stderr, "bench_render: %s\n", e.what());
    return 1;
  }
  std::unique_ptr<bench::RawGlFloor> floor;
  try {
    floor = std::make_unique<bench::RawGlFloor>();
  } catch (const render::EglError& e) {
    std::fprintf(stderr, "bench_render: the floor program could not create its EGL context: %s\n", e.what());
    return 1;
  }
  const render::Scene scene = typical_scene();
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::printf(
      "bench_render: %d rounds x %d frames per figure (median of rounds), %zu primitives; renderer on %s; "
      "floor on %s; LP_NUM_THREADS=%s\n",
      rounds, block, scene.primitives.size(), after->info().display.c_str(), floor->info().display.c_str(),
      threads ? threads : "(unset)");
  std::printf("%-9s %8s %8s %9s | %8s %8s | %8s %8s | %9s %9s %9s\n", "size", "floor", "+tri", "+tri+z",
              "rgb_old", "rgbd_old", "rgb_new", "rgbd_new", "old/floor", "new/floor", "new/tri+z");
  render::RenderResult result;
  for (auto [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
    using Mode = bench::RawGlFloor::Mode;
    floor->resize(w, h);
    const render::Camera cam = eye_in_hand(w, h);
    // warm-up (shader compilation, framebuffer allocation)
    for (auto* r : {before.get(), after.get()})
      for (auto outputs : {render::RenderOutputs::kRgb, render::RenderOutputs::kRgbAndDepth})
        for (int k = 0; k < 10; ++k) r->render_into(scene, cam, outputs, result);
    for (auto mode : {Mode::kClearRead, Mode::kFullScreen, Mode::kFullScreenDepth})
      floor->ms_per_frame(mode, 10);
    std::vector<double> ms[7];
    for (int round = 0; round < rounds; ++round) {
      ms[0].push_back(floor->ms_per_frame(Mode::kClearRead, block));
      ms[1].push_back(floor->ms_per_frame(Mode::kFullScreen, block));
      ms[2].push_back(floor->ms_per_frame(Mode::kFullScreenDepth, block));
      int i = 3;
      for (auto* r : {before.get(), after.get()})
        for (auto outputs : {render::RenderOutputs::kRgb, render::RenderOutputs::kRgbAndDepth}) {
          const auto t0 = Clock::now();
          for (int k = 0; k < block; ++k) r->render_into(scene, cam, outputs, result);
          ms[i++].push_back(ms_since(t0, block));
        }
    }
    double m[7];
    for (int i = 0; i < 7; ++i) m[i] = bench::median(ms[i]);
    std::printf("%4dx%-4d %8.3f %8.3f %9.3f | %8.3f %8.3f | %8.3f %8.3f | %9.2f %9.2f %9.2f\n", w, h, m[0],
                m[1], m[2], m[3], m[4], m[5], m[6], m[3] / m[0], m[5] / m[0], m[5] / m[2]);
  }
  std::printf(
      "(ms per frame; floor = clear + glReadPixels RGBA of a bare FBO, +tri = with one full-screen\n"
      " constant-colour triangle, +tri+z = the same with the depth test on, as every real scene needs)\n");
  // corner extraction on the 640×480 frame
  after->render_into(scene, eye_in_hand(640, 480), render::RenderOutputs::kRgb, result);
  perception::CornerDetector detector;
  const perception::RgbImageView view{result.rgb.data(), result.width, result.height, 0};
  perception::CornerDetection det = detector.detect(view);
  const int n = frames * 5;
  const auto t0 = Clock::now();
  for (int k = 0; k < n; ++k) det = detector.detect(view);
  const double detect_ms = ms_since(t0, n);
  std::printf("corner extraction 640x480: %.3f ms/frame (status %s, goal <= 1 ms)\n", detect_ms,
              std::string(perception::to_string(det.status)).c_str());
  return 0;
}
