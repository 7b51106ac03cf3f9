#include "egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cstdio>
#include <map>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace marionette::internal {
namespace {

std::string EglErrorText(const char* call) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "%s failed (EGL error 0x%04x)", call, eglGetError());
  return buffer;
}

// eglTerminate ends every context of a display, so displays, which EGL shares process-wide,
// are reference-counted across renderers.
std::mutex display_mutex;
std::map<EGLDisplay, int> display_users;

void AcquireDisplay(EGLDisplay display) {
  std::lock_guard lock(display_mutex);
  ++display_users[display];
}

void ReleaseDisplay(EGLDisplay display) {
  std::lock_guard lock(display_mutex);
  if (--display_users[display] == 0) {
    display_users.erase(display);
    eglTerminate(display);
  }
}

// The candidate displays, in order of preference, with a name for messages.
std::vector<std::pair<std::string, EGLDisplay>> CandidateDisplays(std::string* errors) {
  std::vector<std::pair<std::string, EGLDisplay>> displays;
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display != nullptr) {
    EGLDisplay surfaceless =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (surfaceless != EGL_NO_DISPLAY) {
      displays.emplace_back("surfaceless", surfaceless);
    } else {
      *errors += "  surfaceless: " + EglErrorText("eglGetPlatformDisplayEXT") + "\n";
    }
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    EGLDeviceEXT device = nullptr;
    EGLint num_devices = 0;
    if (query_devices != nullptr && query_devices(1, &device, &num_devices) && num_devices > 0) {
      EGLDisplay device_display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
      if (device_display != EGL_NO_DISPLAY) displays.emplace_back("device", device_display);
    }
  } else {
    *errors += "  eglGetPlatformDisplayEXT is not available\n";
  }
  EGLDisplay default_display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (default_display != EGL_NO_DISPLAY) {
    displays.emplace_back("default", default_display);
  } else {
    *errors += "  default: " + EglErrorText("eglGetDisplay(EGL_DEFAULT_DISPLAY)") + "\n";
  }
  return displays;
}

}  // namespace

EglContext::EglContext() {
  std::string errors;
  for (const auto& [name, display] : CandidateDisplays(&errors)) {
    // Initialise the display and choose an RGBA8 / depth 24 / stencil 8 config for desktop GL.
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
      errors += "  " + name + ": " + EglErrorText("eglInitialize") + "\n";
      continue;
    }
    AcquireDisplay(display);
    const EGLint config_attributes[] = {EGL_RED_SIZE,
                                        8,
                                        EGL_GREEN_SIZE,
                                        8,
                                        EGL_BLUE_SIZE,
                                        8,
                                        EGL_ALPHA_SIZE,
                                        8,
                                        EGL_DEPTH_SIZE,
                                        24,
                                        EGL_STENCIL_SIZE,
                                        8,
                                        EGL_COLOR_BUFFER_TYPE,
                                        EGL_RGB_BUFFER,
                                        EGL_SURFACE_TYPE,
                                        EGL_PBUFFER_BIT,
                                        EGL_RENDERABLE_TYPE,
                                        EGL_OPENGL_BIT,
                                        EGL_NONE};
    EGLConfig config = nullptr;
    EGLint num_configs = 0;
    if (!eglChooseConfig(display, config_attributes, &config, 1, &num_configs) || num_configs < 1) {
      errors += "  " + name + ": " + EglErrorText("eglChooseConfig (RGBA8, depth 24, stencil 8)") +
                ", " + std::to_string(num_configs) + " configs\n";
      ReleaseDisplay(display);
      continue;
    }
    // Create a desktop OpenGL context and make it current without a surface.
    if (!eglBindAPI(EGL_OPENGL_API)) {
      errors += "  " + name + ": " + EglErrorText("eglBindAPI(EGL_OPENGL_API)") + "\n";
      ReleaseDisplay(display);
      continue;
    }
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
    if (context == EGL_NO_CONTEXT) {
      errors += "  " + name + ": " + EglErrorText("eglCreateContext") + "\n";
      ReleaseDisplay(display);
      continue;
    }
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
      errors += "  " + name + ": " + EglErrorText("eglMakeCurrent (no surface)") + "\n";
      eglDestroyContext(display, context);
      ReleaseDisplay(display);
      continue;
    }
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    display_ = display;
    context_ = context;
    platform_ = name;
    gl_renderer_ = renderer != nullptr ? renderer : "unknown";
    return;
  }
  throw std::runtime_error(
      "OffscreenRenderer: cannot create a headless OpenGL context with EGL:\n" + errors +
      "Expected Mesa's EGL (Debian packages libegl1 libegl1-mesa libgl1-mesa-dri) or an EGL "
      "device driver.");
}

EglContext::~EglContext() {
  if (context_ == nullptr) return;
  if (eglGetCurrentContext() == context_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(display_, context_);
  ReleaseDisplay(display_);
}

void EglContext::MakeCurrent() {
  if (eglGetCurrentContext() == context_) return;
  // The bound client API is per thread.
  if (!eglBindAPI(EGL_OPENGL_API) ||
      !eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
    throw std::runtime_error("OffscreenRenderer: " + EglErrorText("eglMakeCurrent"));
  }
}

}  // namespace marionette::internal
