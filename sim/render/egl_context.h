// An offscreen OpenGL 3.3 core context through EGL, on the best EGL device the machine offers
// (docs/design.md §6): an NVIDIA device (EGL_NV_device_cuda), then another hardware device, then Mesa's
// software device (llvmpipe), then the surfaceless platform.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace vsgrasp::render {

/// Every EGL/GL failure of the renderer: EGL missing, eglInitialize errors, no config, context creation,
/// incomplete framebuffer, black frames. The message names EGL, the failing call, the error code, and what
/// to install or set.
class EglError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Which EGL display to use. kAuto tries devices (NVIDIA first, Mesa software last) then surfaceless;
/// the environment variable VSGRASP_EGL_BACKEND=auto|device|surfaceless overrides kAuto.
enum class EglBackend { kAuto, kDevice, kSurfaceless };

struct EglOptions {
  EglBackend backend = EglBackend::kAuto;
  /// With kDevice (or kAuto), use this eglQueryDevicesEXT index only; −1 = by preference.
  int device_index = -1;
};

/// What was chosen, for logs.
struct EglInfo {
  std::string display;      // e.g. "EGL device 0 [EGL_MESA_device_software]" or "surfaceless platform"
  std::string egl_vendor;   // eglQueryString(EGL_VENDOR)
  std::string egl_version;  // eglQueryString(EGL_VERSION)
  std::string gl_vendor;    // glGetString(GL_VENDOR)
  std::string gl_renderer;  // glGetString(GL_RENDERER)
  std::string gl_version;   // glGetString(GL_VERSION)
  bool software = false;    // llvmpipe/softpipe/swrast
  std::vector<std::string> warnings;  // e.g. an NVIDIA GPU is present but no NVIDIA EGL device

  /// One line: display, GL_VENDOR, GL_RENDERER, GL_VERSION, then warnings.
  std::string summary() const;
};

/// Owns one EGL display reference and one GL context. Not copyable; movable is not needed.
/// The context is current on the creating thread after construction; make_current() before GL calls when
/// several contexts share a thread.
class EglContext {
 public:
  /// Throws EglError with the failing call, the EGL error code and the remedy.
  explicit EglContext(const EglOptions& options);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Makes this context current on the calling thread (cheap when it already is). Throws EglError.
  void make_current();
  const EglInfo& info() const { return info_; }

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  void* surface_ = nullptr;  // EGLSurface: a 1×1 pbuffer only where surfaceless contexts are missing
  EglInfo info_;
};

/// Name of an EGL error code, e.g. 0x3001 → "EGL_NOT_INITIALIZED".
std::string egl_error_name(int code);

/// The remedy sentence appended to every EglError message.
std::string egl_remedy();

}  // namespace vsgrasp::render
