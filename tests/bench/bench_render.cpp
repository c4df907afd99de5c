// bench_render: ms per frame for render + readback of a typical scene (15 primitives) at 320×240 and
// 640×480, beside the floor — a minimal EGL program that only clears and reads back an FBO of the same
// size (raw EGL/GL calls, written here) — and ms per 640×480 frame for corner extraction.
// Usage: bench_render [frames=200]. Each figure is the median over 10 interleaved rounds of frames/10
// frames (the machine is shared; interleaving keeps load swings out of the ratios). "old" is the renderer
// with RendererOptions{rgba_readback = false, cull_outside_frustum = false}, "new" its defaults.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "perception/corner_detector.h"
#include "sim/render/gl.h"
#include "sim/render/renderer.h"

namespace {

using namespace vsgrasp;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0, int n) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / n;
}

// The floor: one EGL context on the first NVIDIA device (else device 0, else surfaceless), one FBO,
// glClear + glReadPixels per frame.
struct Floor {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  std::string label;

  bool init() {
    auto query = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto query_string =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
    EGLDeviceEXT devices[16];
    EGLint n = 0;
    if (query && query_string && query(16, devices, &n) && n > 0) {
      int pick = 0;
      for (int i = 0; i < n; ++i) {
        const char* e = query_string(devices[i], EGL_EXTENSIONS);
        if (e && std::strstr(e, "EGL_NV_device_cuda")) {
          pick = i;
          break;
        }
      }
      display = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[pick], nullptr);
      label = "EGL device " + std::to_string(pick);
    }
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) {
      display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      label = "surfaceless";
      if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) return false;
    }
    eglBindAPI(EGL_OPENGL_API);
    const EGLint cfg_attr[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                               EGL_NONE};
    EGLConfig cfg;
    EGLint nc = 0;
    if (!eglChooseConfig(display, cfg_attr, &cfg, 1, &nc) || nc == 0) {
      std::fprintf(stderr, "floor: eglChooseConfig 0x%x\n", eglGetError());
      return false;
    }
    const EGLint ctx_attr[] = {EGL_CONTEXT_MAJOR_VERSION,
                               3,
                               EGL_CONTEXT_MINOR_VERSION,
                               3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
    context = eglCreateContext(display, cfg, EGL_NO_CONTEXT, ctx_attr);
    if (context == EGL_NO_CONTEXT) std::fprintf(stderr, "floor: eglCreateContext 0x%x\n", eglGetError());
    return context != EGL_NO_CONTEXT;
  }

  // One FBO of w×h (RGBA8 + 32F depth, as the renderer's) and, for the triangle modes, a constant-colour
  // full-screen triangle: the cost of drawing anything at all, which on llvmpipe is most of a frame.
  enum class Mode { kClearRead, kTriangle, kTriangleDepth };
  struct Target {
    GLuint fbo = 0, rb[2] = {0, 0}, prog = 0, vao = 0;
    int w = 0, h = 0;
    std::vector<unsigned char> buf;
  };

  Target prepare(int w, int h) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context);
    Target t;
    t.w = w;
    t.h = h;
    glGenFramebuffers(1, &t.fbo);
    glGenRenderbuffers(2, t.rb);
    glBindRenderbuffer(GL_RENDERBUFFER, t.rb[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, t.rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.rb[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.rb[1]);
    glViewport(0, 0, w, h);
    t.buf.resize(static_cast<std::size_t>(w) * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    const char* vs =
        "#version 330 core\nvoid main(){vec2 p=vec2((gl_VertexID&1)*4-1,(gl_VertexID&2)*2-1);"
        "gl_Position=vec4(p,0.5,1);}";
    const char* fs = "#version 330 core\nout vec4 c;void main(){c=vec4(0.2,0.6,0.3,1);}";
    t.prog = glCreateProgram();
    for (auto [type, src] : {std::pair{GL_VERTEX_SHADER, vs}, std::pair{GL_FRAGMENT_SHADER, fs}}) {
      const GLuint sh = glCreateShader(type);
      glShaderSource(sh, 1, &src, nullptr);
      glCompileShader(sh);
      glAttachShader(t.prog, sh);
    }
    glLinkProgram(t.prog);
    glGenVertexArrays(1, &t.vao);
    return t;
  }

  // ms per frame over `frames` frames of clear (+ triangle) + glReadPixels(GL_RGBA).
  double ms_per_frame(Target& t, Mode mode, int frames) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context);
    glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    if (mode == Mode::kTriangleDepth)
      glEnable(GL_DEPTH_TEST);
    else
      glDisable(GL_DEPTH_TEST);
    const auto t0 = Clock::now();
    for (int i = 0; i < frames; ++i) {
      glClearColor(0.1f * (i % 7), 0.5f, 0.7f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      if (mode != Mode::kClearRead) {
        glUseProgram(t.prog);
        glBindVertexArray(t.vao);
        glDrawArrays(GL_TRIANGLES, 0, 3);
      }
      glReadPixels(0, 0, t.w, t.h, GL_RGBA, GL_UNSIGNED_BYTE, t.buf.data());
    }
    return ms_since(t0, frames);
  }

  void release(Target& t) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context);
    glDeleteProgram(t.prog);
    glDeleteVertexArrays(1, &t.vao);
    glDeleteFramebuffers(1, &t.fbo);
    glDeleteRenderbuffers(2, t.rb);
  }
};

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

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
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
  Floor floor;
  if (!floor.init()) {
    std::fprintf(stderr, "bench_render: the floor program could not create its EGL context\n");
    return 1;
  }
  const render::Scene scene = typical_scene();
  const char* threads = std::getenv("LP_NUM_THREADS");
  std::printf(
      "bench_render: %d rounds x %d frames per figure (median of rounds), %zu primitives; renderer on %s; "
      "floor on %s; LP_NUM_THREADS=%s\n",
      rounds, block, scene.primitives.size(), after->info().display.c_str(), floor.label.c_str(),
      threads ? threads : "(unset)");
  std::printf("%-9s %8s %8s %9s | %8s %8s | %8s %8s | %9s %9s %9s\n", "size", "floor", "+tri", "+tri+z",
              "rgb_old", "rgbd_old", "rgb_new", "rgbd_new", "old/floor", "new/floor", "new/tri+z");
  render::RenderResult result;
  for (auto [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
    Floor::Target target = floor.prepare(w, h);
    const render::Camera cam = eye_in_hand(w, h);
    // warm-up (shader compilation, framebuffer allocation)
    for (auto* r : {before.get(), after.get()})
      for (auto outputs : {render::RenderOutputs::kRgb, render::RenderOutputs::kRgbAndDepth})
        for (int k = 0; k < 10; ++k) r->render_into(scene, cam, outputs, result);
    for (auto mode : {Floor::Mode::kClearRead, Floor::Mode::kTriangle, Floor::Mode::kTriangleDepth})
      floor.ms_per_frame(target, mode, 10);
    std::vector<double> ms[7];
    for (int round = 0; round < rounds; ++round) {
      ms[0].push_back(floor.ms_per_frame(target, Floor::Mode::kClearRead, block));
      ms[1].push_back(floor.ms_per_frame(target, Floor::Mode::kTriangle, block));
      ms[2].push_back(floor.ms_per_frame(target, Floor::Mode::kTriangleDepth, block));
      int i = 3;
      for (auto* r : {before.get(), after.get()})
        for (auto outputs : {render::RenderOutputs::kRgb, render::RenderOutputs::kRgbAndDepth}) {
          const auto t0 = Clock::now();
          for (int k = 0; k < block; ++k) r->render_into(scene, cam, outputs, result);
          ms[i++].push_back(ms_since(t0, block));
        }
    }
    floor.release(target);
    double m[7];
    for (int i = 0; i < 7; ++i) m[i] = median(ms[i]);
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
