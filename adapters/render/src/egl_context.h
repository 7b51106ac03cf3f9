#pragma once
// A windowless OpenGL context (desktop GL, compatibility profile, as MuJoCo's renderer needs)
// made with EGL. Tries, in order: the Mesa surfaceless platform (llvmpipe or a Mesa GPU driver,
// no display needed), the first EGL device (NVIDIA headless), and the default display.
// Throws std::runtime_error naming the EGL call and error code of every attempt when none works.
// Not thread-safe; MakeCurrent binds the context to the calling thread.

#include <string>

namespace marionette::internal {

class EglContext {
 public:
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // Makes the context current on this thread (a no-op when it already is).
  void MakeCurrent();
  // "surfaceless", "device" or "default"; and the GL_RENDERER string, e.g. "llvmpipe (...)".
  const std::string& platform() const { return platform_; }
  const std::string& gl_renderer() const { return gl_renderer_; }

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string platform_;
  std::string gl_renderer_;
};

}  // namespace marionette::internal
