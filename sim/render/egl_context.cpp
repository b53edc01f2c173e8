#include "sim/render/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "sim/render/render_error.h"

namespace handover::sim::detail {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw RenderError("EGL: " + what + " (EGL error 0x" + [] {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%x", static_cast<unsigned>(eglGetError()));
    return std::string(buf);
  }() + ")");
}

bool hasExtension(const char* list, const char* name) {
  if (list == nullptr)
    return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p != nullptr; p = std::strstr(p + n, name)) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
      return true;
  }
  return false;
}

}  // namespace

EglContext::EglContext() {
  // eglGetDisplay(EGL_DEFAULT_DISPLAY) needs X or Wayland; the surfaceless platform needs nothing.
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!hasExtension(client_ext, "EGL_MESA_platform_surfaceless")) {
    throw RenderError("EGL: no surfaceless Mesa platform (install libegl-mesa0)");
  }
  EGLDisplay display =
      eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display == EGL_NO_DISPLAY)
    fail("eglGetPlatformDisplay(SURFACELESS_MESA) failed");
  if (eglInitialize(display, nullptr, nullptr) != EGL_TRUE)
    fail("eglInitialize failed");
  // Never eglTerminate: the display is one per process and other renderers may be using it.
  display_ = display;
  if (!hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
    throw RenderError("EGL: EGL_KHR_surfaceless_context missing (need Mesa's EGL driver)");
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    fail("eglBindAPI(EGL_OPENGL_API) failed");
  }
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                   EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint n_configs = 0;
  if (eglChooseConfig(display, config_attribs, &config, 1, &n_configs) != EGL_TRUE ||
      n_configs < 1) {
    config = nullptr;  // EGL_KHR_no_config_context: Mesa accepts a context without a config.
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                    4,
                                    EGL_CONTEXT_MINOR_VERSION,
                                    5,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                    EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) {
    fail("cannot create an OpenGL 4.5 core context");
  }
  context_ = context;
  makeCurrent();
}

EglContext::~EglContext() {
  if (eglGetCurrentContext() == context_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(display_, context_);
}

void EglContext::makeCurrent() {
  if (eglGetCurrentContext() == context_)
    return;
  if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) != EGL_TRUE) {
    fail("eglMakeCurrent(surfaceless) failed");
  }
}

}  // namespace handover::sim::detail
