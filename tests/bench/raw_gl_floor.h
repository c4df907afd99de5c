// The renderer's floors: a minimal GL program on the renderer's own EGL path (render::EglContext: the
// same device order, the same pbuffer/surfaceless choice), one FBO of exactly the image size with RGBA8
// colour and 32F depth as the renderer's, and glReadPixels(GL_RGBA) of every frame. What a frame draws
// is the Mode:
//   kClearRead        clear + readback only;
//   kFullScreen       + one constant-colour full-screen triangle;
//   kFullScreenDepth  the same with the depth test on;
//   kSceneTriangles   + the scene's own triangles (set_triangles) with the simplest shader (positions
//                     through one clip_T_world matrix, one constant colour), depth test and back-face
//                     culling on as in the renderer, one draw call for all of them.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sim/render/egl_context.h"

namespace vsgrasp::bench {

class RawGlFloor {
 public:
  enum class Mode { kClearRead, kFullScreen, kFullScreenDepth, kSceneTriangles };

  /// Creates the context, both shader programs and the vertex buffer. Throws render::EglError.
  explicit RawGlFloor(const render::EglOptions& options = {});
  ~RawGlFloor();
  RawGlFloor(const RawGlFloor&) = delete;
  RawGlFloor& operator=(const RawGlFloor&) = delete;

  const render::EglInfo& info() const { return context_->info(); }

  /// (Re)allocates the framebuffer at width × height. Throws render::EglError if it is incomplete.
  void resize(int width, int height);
  /// The triangles of kSceneTriangles: world-frame positions, 9 floats a triangle (x y z of 3 vertices),
  /// and the matrix from world to clip coordinates (the renderer's, flip of y included: front faces are
  /// clockwise on screen).
  void set_triangles(const std::vector<float>& xyz, const Eigen::Matrix4f& clip_T_world);
  int triangles() const { return triangles_; }

  /// Draws and reads back `frames` frames in `mode`; wall-clock ms per frame.
  double ms_per_frame(Mode mode, int frames);

 private:
  std::unique_ptr<render::EglContext> context_;
  unsigned fbo_ = 0, rb_[2] = {0, 0};
  unsigned scene_program_ = 0, full_screen_program_ = 0, vao_scene_ = 0, vao_empty_ = 0, vbo_ = 0;
  int u_clip_T_world_ = -1;
  int width_ = 0, height_ = 0, triangles_ = 0;
  Eigen::Matrix4f clip_T_world_ = Eigen::Matrix4f::Identity();
  std::vector<unsigned char> pixels_;
};

}  // namespace vsgrasp::bench
