// bench_render: ms per frame for render + readback of a typical scene (15 primitives) at 320×240 and
// 640×480, beside the floor — a minimal EGL program that only clears and reads back an FBO of the same
// size (raw EGL/GL calls, written here) — and ms per 640×480 frame for corner extraction.
// Usage: bench_render [frames=200]
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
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

  // with_triangle: also draw one full-screen triangle with a constant-colour shader (the cost of drawing
  // anything at all, which on llvmpipe is most of a frame).
  double ms_per_frame(int w, int h, int frames, bool with_triangle = false) {
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context);
    GLuint fbo, rb[2];
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(2, rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    glViewport(0, 0, w, h);
    std::vector<unsigned char> buf(static_cast<std::size_t>(w) * h * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    GLuint prog = 0, vao = 0;
    if (with_triangle) {
      const char* vs =
          "#version 330 core\nvoid main(){vec2 p=vec2((gl_VertexID&1)*4-1,(gl_VertexID&2)*2-1);"
          "gl_Position=vec4(p,0.5,1);}";
      const char* fs = "#version 330 core\nout vec4 c;void main(){c=vec4(0.2,0.6,0.3,1);}";
      prog = glCreateProgram();
      for (auto [type, src] : {std::pair{GL_VERTEX_SHADER, vs}, std::pair{GL_FRAGMENT_SHADER, fs}}) {
        const GLuint sh = glCreateShader(type);
        glShaderSource(sh, 1, &src, nullptr);
        glCompileShader(sh);
        glAttachShader(prog, sh);
      }
      glLinkProgram(prog);
      glGenVertexArrays(1, &vao);
    }
    auto frame = [&](int i) {
      glClearColor(0.1f * (i % 7), 0.5f, 0.7f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      if (with_triangle) {
        glUseProgram(prog);
        glBindVertexArray(vao);
        glDrawArrays(GL_TRIANGLES, 0, 3);
      }
      glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, buf.data());
    };
    for (int i = 0; i < 10; ++i) frame(i);
    const auto t0 = Clock::now();
    for (int i = 0; i < frames; ++i) frame(i);
    const double ms = ms_since(t0, frames);
    if (with_triangle) {
      glDeleteProgram(prog);
      glDeleteVertexArrays(1, &vao);
    }
    glDeleteFramebuffers(1, &fbo);
    glDeleteRenderbuffers(2, rb);
    return ms;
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

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 200;
  std::unique_ptr<render::Renderer> renderer;
  try {
    renderer = render::Renderer::create();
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
  std::printf("bench_render: %d frames each, %zu primitives; renderer on %s; floor on %s\n", frames,
              scene.primitives.size(), renderer->info().display.c_str(), floor.label.c_str());
  std::printf("%-9s %10s %12s %12s %12s %10s %10s %12s\n", "size", "floor_ms", "floor+tri_ms", "rgb_ms",
              "rgb+depth_ms", "rgb/floor", "rgbd/floor", "rgb/floor+tri");
  render::RenderResult result;
  for (auto [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
    const double floor_ms = floor.ms_per_frame(w, h, frames);
    const double floor_tri_ms = floor.ms_per_frame(w, h, frames, true);
    const render::Camera cam = eye_in_hand(w, h);
    double ms[2];
    int i = 0;
    for (auto outputs : {render::RenderOutputs::kRgb, render::RenderOutputs::kRgbAndDepth}) {
      for (int k = 0; k < 10; ++k) renderer->render_into(scene, cam, outputs, result);
      const auto t0 = Clock::now();
      for (int k = 0; k < frames; ++k) renderer->render_into(scene, cam, outputs, result);
      ms[i++] = ms_since(t0, frames);
    }
    std::printf("%4dx%-4d %10.3f %12.3f %12.3f %12.3f %10.2f %10.2f %12.2f\n", w, h, floor_ms, floor_tri_ms,
                ms[0], ms[1], ms[0] / floor_ms, ms[1] / floor_ms, ms[0] / floor_tri_ms);
  }
  // corner extraction on the 640×480 frame
  renderer->render_into(scene, eye_in_hand(640, 480), render::RenderOutputs::kRgb, result);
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
