// An injected fault for the tests (LD_PRELOAD): the first process to call eglInitialize fails every
// eglInitialize call it makes, as on a node whose GPU is lost; every other process gets the real one.
// The first process is the one that creates the file VSGRASP_TEST_EGL_FAILURE_TOKEN names.
#include <EGL/egl.h>
#include <dlfcn.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>

extern "C" EGLBoolean eglInitialize(EGLDisplay display, EGLint* major, EGLint* minor) {
  static const bool fail = [] {
    const char* token = std::getenv("VSGRASP_TEST_EGL_FAILURE_TOKEN");
    if (!token) return false;
    const int fd = ::open(token, O_CREAT | O_EXCL | O_WRONLY, 0644);
    if (fd < 0) return false;
    ::close(fd);
    return true;
  }();
  if (fail) return EGL_FALSE;
  using Initialize = EGLBoolean (*)(EGLDisplay, EGLint*, EGLint*);
  static const auto real = reinterpret_cast<Initialize>(::dlsym(RTLD_NEXT, "eglInitialize"));
  return real ? real(display, major, minor) : EGL_FALSE;
}
