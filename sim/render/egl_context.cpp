#include "sim/render/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>

#include "sim/render/gl.h"

namespace vsgrasp::render {
namespace {

// eglTerminate ends a display for every context on it, and displays are per-device singletons: count
// the references so that two renderers on one device do not pull the display from under each other.
std::mutex g_display_mutex;
std::map<EGLDisplay, int>& display_refs() {
  static std::map<EGLDisplay, int> refs;
  return refs;
}

void release_display(EGLDisplay display) {
  std::lock_guard<std::mutex> lock(g_display_mutex);
  auto it = display_refs().find(display);
  if (it == display_refs().end()) return;
  if (--it->second == 0) {
    eglTerminate(display);
    display_refs().erase(it);
  }
}

bool has_extension(const char* list, const std::string& name) {
  if (list == nullptr) return false;
  std::istringstream in(list);
  std::string token;
  while (in >> token)
    if (token == name) return true;
  return false;
}

std::string hex(int code) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "0x%04X", code);
  return buf;
}

std::string call_failed(const std::string& call) {
  const EGLint code = eglGetError();
  return call + " failed (" + hex(code) + " " + egl_error_name(code) + ")";
}

struct Candidate {
  std::string label;
  EGLenum platform = 0;
  void* native = nullptr;  // EGLDeviceEXT for devices
  int rank = 0;            // lower is preferred
  bool software = false;
};

// The backend asked for: options.backend, or under kAuto the VSGRASP_EGL_BACKEND override.
EglBackend resolve_backend(const EglOptions& options) {
  EglBackend backend = options.backend;
  if (backend == EglBackend::kAuto) {
    if (const char* env = std::getenv("VSGRASP_EGL_BACKEND")) {
      const std::string v = env;
      if (v == "device")
        backend = EglBackend::kDevice;
      else if (v == "surfaceless")
        backend = EglBackend::kSurfaceless;
      else if (v != "auto" && !v.empty())
        throw EglError("EGL: VSGRASP_EGL_BACKEND must be auto, device or surfaceless, got '" + v + "'");
    }
  }
  return backend;
}

// Device i ranked by its extensions: NVIDIA 0, other hardware 1, Mesa's software device 2.
Candidate classify_device(EGLint i, EGLDeviceEXT device, const char* exts) {
  Candidate c;
  c.platform = EGL_PLATFORM_DEVICE_EXT;
  c.native = device;
  if (has_extension(exts, "EGL_NV_device_cuda")) {
    c.rank = 0;
    c.label = "EGL device " + std::to_string(i) + " [NVIDIA, EGL_NV_device_cuda]";
  } else if (has_extension(exts, "EGL_MESA_device_software")) {
    c.rank = 2;
    c.software = true;
    c.label = "EGL device " + std::to_string(i) + " [Mesa software, EGL_MESA_device_software]";
  } else {
    c.rank = 1;
    c.label = "EGL device " + std::to_string(i) +
              (has_extension(exts, "EGL_EXT_device_drm") ? " [DRM hardware]" : " [other]");
  }
  return c;
}

// The `count` devices eglQueryDevicesEXT reports (or only options.device_index), in device order; notes
// a missing index and warns when an NVIDIA driver is loaded but EGL offers no NVIDIA device.
void add_enumerated_devices(PFNEGLQUERYDEVICESEXTPROC query_devices,
                            PFNEGLQUERYDEVICESTRINGEXTPROC query_string, EGLint count,
                            const EglOptions& options, std::vector<Candidate>& out,
                            std::vector<std::string>& notes, std::vector<std::string>& warnings) {
  std::vector<EGLDeviceEXT> devices(std::max<EGLint>(count, 0));
  if (count > 0) query_devices(count, devices.data(), &count);
  if (count == 0) notes.push_back("eglQueryDevicesEXT found no EGL device");
  bool any_nvidia = false;
  for (EGLint i = 0; i < count; ++i) {
    if (options.device_index >= 0 && i != options.device_index) continue;
    const char* exts = query_string(devices[i], EGL_EXTENSIONS);
    const Candidate c = classify_device(i, devices[i], exts);
    if (c.rank == 0) any_nvidia = true;
    out.push_back(c);
  }
  if (options.device_index >= count)
    notes.push_back("device_index " + std::to_string(options.device_index) + " requested but only " +
                    std::to_string(count) + " EGL devices exist");
  // libglvnd falls back to Mesa silently when the NVIDIA vendor JSON is missing (docs/design.md §6).
  std::error_code ec;
  if (!any_nvidia && std::filesystem::exists("/proc/driver/nvidia/version", ec))
    warnings.push_back(
        "an NVIDIA driver is loaded but EGL offers no NVIDIA device: rendering falls back to Mesa "
        "(check /usr/share/glvnd/egl_vendor.d/10_nvidia.json and libnvidia-egl)");
}

// The EGL device candidates, best rank first (stable within a rank); notes why there are none.
void add_device_candidates(const char* client, const EglOptions& options, std::vector<Candidate>& out,
                           std::vector<std::string>& notes, std::vector<std::string>& warnings) {
  auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto query_string =
      reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
  EGLint count = 0;
  if (!has_extension(client, "EGL_EXT_device_enumeration") && !has_extension(client, "EGL_EXT_device_base")) {
    notes.push_back("EGL_EXT_device_enumeration is not offered");
  } else if (query_devices == nullptr || query_string == nullptr) {
    notes.push_back("eglGetProcAddress(eglQueryDevicesEXT) returned null");
  } else if (!query_devices(0, nullptr, &count)) {
    notes.push_back(call_failed("eglQueryDevicesEXT"));
  } else {
    add_enumerated_devices(query_devices, query_string, count, options, out, notes, warnings);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Candidate& a, const Candidate& b) { return a.rank < b.rank; });
}

// Mesa's surfaceless platform, last of all, where the client extensions offer it.
void add_surfaceless_candidate(const char* client, std::vector<Candidate>& out,
                               std::vector<std::string>& notes) {
  if (has_extension(client, "EGL_MESA_platform_surfaceless")) {
    Candidate c;
    c.platform = EGL_PLATFORM_SURFACELESS_MESA;
    c.rank = 3;
    c.label = "surfaceless platform (EGL_MESA_platform_surfaceless)";
    out.push_back(c);
  } else {
    notes.push_back("EGL_MESA_platform_surfaceless is not offered");
  }
}

// The displays to try, in order of preference: devices (unless surfaceless is forced), then the
// surfaceless platform (unless devices are forced).
std::vector<Candidate> list_candidates(const EglOptions& options, std::vector<std::string>& notes,
                                       std::vector<std::string>& warnings) {
  const EglBackend backend = resolve_backend(options);
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (client == nullptr) {
    notes.push_back(call_failed("eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS)") +
                    ": no EGL client extensions, i.e. no usable EGL vendor library");
    return {};
  }
  std::vector<Candidate> out;
  if (backend != EglBackend::kSurfaceless) add_device_candidates(client, options, out, notes, warnings);
  if (backend != EglBackend::kDevice) add_surfaceless_candidate(client, out, notes);
  return out;
}

// What one candidate opened: its display reference, the current context and, where surfaceless
// contexts are missing, the 1×1 pbuffer it is current on.
struct OpenedContext {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
};

// eglGetPlatformDisplay and eglInitialize, counting the display's reference; false with a note.
bool open_display(const Candidate& c, EGLDisplay& display, std::vector<std::string>& notes) {
  display = eglGetPlatformDisplay(c.platform, c.native, nullptr);
  if (display == EGL_NO_DISPLAY) {
    notes.push_back(c.label + ": " + call_failed("eglGetPlatformDisplay"));
    return false;
  }
  EGLint major = 0, minor = 0;
  std::lock_guard<std::mutex> lock(g_display_mutex);
  if (!eglInitialize(display, &major, &minor)) {
    notes.push_back(c.label + ": " + call_failed("eglInitialize"));
    return false;
  }
  ++display_refs()[display];
  return true;
}

// An 8-bit RGB OpenGL config with pbuffers, else any OpenGL config; false with the reason in `why`.
bool choose_config(EGLDisplay display, EGLConfig& config, std::string& why) {
  const EGLint config_attribs[] = {
      EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,  EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
      EGL_SURFACE_TYPE,    EGL_PBUFFER_BIT, EGL_NONE};
  EGLint n_configs = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &n_configs) || n_configs == 0) {
    // Some devices offer no pbuffer configs; the surfaceless context does not need one.
    const EGLint relaxed[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_DONT_CARE, EGL_NONE};
    if (!eglChooseConfig(display, relaxed, &config, 1, &n_configs) || n_configs == 0) {
      why = n_configs == 0 ? "eglChooseConfig found no OpenGL config" : call_failed("eglChooseConfig");
      return false;
    }
  }
  return true;
}

// An OpenGL 3.3 core context made current without a surface, else on a 1×1 pbuffer (we still render
// into our own FBO); on failure destroys what it made and gives the reason in `why`.
bool create_current_context(EGLDisplay display, EGLConfig config, OpenedContext& opened, std::string& why) {
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                    3,
                                    EGL_CONTEXT_MINOR_VERSION,
                                    3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) {
    why = call_failed("eglCreateContext(OpenGL 3.3 core)");
    return false;
  }
  EGLSurface surface = EGL_NO_SURFACE;
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    // Without EGL_KHR_surfaceless_context: a 1×1 pbuffer.
    const EGLint pb[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    surface = eglCreatePbufferSurface(display, config, pb);
    if (surface == EGL_NO_SURFACE || !eglMakeCurrent(display, surface, surface, context)) {
      why = call_failed("eglMakeCurrent");
      if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
      eglDestroyContext(display, context);
      return false;
    }
  }
  opened.context = context;
  opened.surface = surface;
  return true;
}

std::string gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("(null)");
}

// The chosen display's EGL and GL strings, and whether GL renders in software.
void describe(const Candidate& c, EGLDisplay display, EglInfo& info) {
  info.display = c.label;
  const char* vendor = eglQueryString(display, EGL_VENDOR);
  const char* version = eglQueryString(display, EGL_VERSION);
  info.egl_vendor = vendor ? vendor : "";
  info.egl_version = version ? version : "";
  info.gl_vendor = gl_string(GL_VENDOR);
  info.gl_renderer = gl_string(GL_RENDERER);
  info.gl_version = gl_string(GL_VERSION);
  const std::string& r = info.gl_renderer;
  info.software = c.software || r.find("llvmpipe") != std::string::npos ||
                  r.find("softpipe") != std::string::npos || r.find("swrast") != std::string::npos;
}

// One candidate from display to a current context whose GL dispatches to it; on failure notes why,
// undoes what it made and releases the display.
bool try_candidate(const Candidate& c, OpenedContext& opened, EglInfo& info,
                   std::vector<std::string>& notes) {
  if (!open_display(c, opened.display, notes)) return false;
  auto fail = [&](const std::string& what) {
    notes.push_back(c.label + ": " + what);
    release_display(opened.display);
    return false;
  };
  if (!eglBindAPI(EGL_OPENGL_API)) return fail(call_failed("eglBindAPI(EGL_OPENGL_API)"));
  EGLConfig config = nullptr;
  std::string why;
  if (!choose_config(opened.display, config, why)) return fail(why);
  if (!create_current_context(opened.display, config, opened, why)) return fail(why);
  describe(c, opened.display, info);
  if (info.gl_vendor == "(null)") {
    eglMakeCurrent(opened.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (opened.surface != EGL_NO_SURFACE) eglDestroySurface(opened.display, opened.surface);
    eglDestroyContext(opened.display, opened.context);
    return fail(
        "glGetString(GL_VENDOR) returned null after eglMakeCurrent (GL library does not dispatch to EGL)");
  }
  return true;
}

// The EglError message when no candidate gave a context: every note, the vendor override, the remedy.
std::string no_context_message(bool no_candidates, const std::vector<std::string>& notes) {
  std::string msg = "EGL: could not create an offscreen OpenGL 3.3 context.";
  if (no_candidates) msg += " No EGL display candidate was found.";
  for (const auto& n : notes) msg += " [" + n + "]";
  if (const char* env = std::getenv("__EGL_VENDOR_LIBRARY_FILENAMES"))
    msg += std::string(" (__EGL_VENDOR_LIBRARY_FILENAMES=") + env + ")";
  msg += " " + egl_remedy();
  return msg;
}

}  // namespace

std::string egl_error_name(int code) {
  switch (code) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
      return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
      return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
      return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
      return "EGL_CONTEXT_LOST";
    default:
      return "unknown EGL error";
  }
}

std::string egl_remedy() {
  return "Remedy: install Mesa's EGL and software GL (apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri "
         "libopengl0); if __EGL_VENDOR_LIBRARY_FILENAMES is set, point it at an existing vendor file such as "
         "/usr/share/glvnd/egl_vendor.d/50_mesa.json or unset it; on NVIDIA machines install the driver's "
         "EGL "
         "library (10_nvidia.json); force a backend with VSGRASP_EGL_BACKEND=device|surfaceless.";
}

std::string EglInfo::summary() const {
  std::string s =
      display + ", GL_VENDOR=" + gl_vendor + ", GL_RENDERER=" + gl_renderer + ", GL_VERSION=" + gl_version;
  for (const auto& w : warnings) s += "; warning: " + w;
  return s;
}

EglContext::EglContext(const EglOptions& options) {
  std::vector<std::string> notes;
  const std::vector<Candidate> candidates = list_candidates(options, notes, info_.warnings);
  for (const Candidate& c : candidates) {
    OpenedContext opened;
    if (!try_candidate(c, opened, info_, notes)) continue;
    display_ = opened.display;
    context_ = opened.context;
    surface_ = opened.surface;
    return;
  }
  throw EglError(no_context_message(candidates.empty(), notes));
}

EglContext::~EglContext() {
  if (display_ == nullptr) return;
  if (eglGetCurrentContext() == context_)
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (surface_ != nullptr) eglDestroySurface(display_, surface_);
  eglDestroyContext(display_, context_);
  release_display(display_);
}

void EglContext::make_current() {
  if (eglGetCurrentContext() == context_) return;
  if (!eglMakeCurrent(display_, surface_, surface_, context_))
    throw EglError("EGL: " + call_failed("eglMakeCurrent") + " when switching to the renderer's context. " +
                   egl_remedy());
}

}  // namespace vsgrasp::render
