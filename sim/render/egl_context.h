#pragma once
// A headless OpenGL 4.5 core context on Mesa's surfaceless EGL platform (no display, no window;
// Qt's QOpenGLContext cannot do this offscreen). Internal to the renderer.

namespace handover::sim::detail {

class EglContext {
 public:
  EglContext();  ///< Throws RenderError naming the failed step.
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Contexts are current per thread; cheap when already current on this thread.
  void makeCurrent();

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace handover::sim::detail
