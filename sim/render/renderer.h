// The offscreen renderer: draws a Scene (boxes and cylinders, flat-shaded or lit per pixel with shadows,
// Scene::lighting) from a Camera into its own framebuffer of exactly the image size (no MSAA) and reads
// back RGB and depth.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sim/render/egl_context.h"
#include "sim/render/lighting.h"
#include "sim/render/scene.h"
#include "sim/render/shaders.h"

namespace vsgrasp::render {

struct RendererOptions {
  EglOptions egl;
  /// Flat mode (LightingMode::kFlat): colour = rgb · (ambient + diffuse · max(0, n·(−light_dir))),
  /// clamped to [0, 1]. The lit mode takes its coefficients from Scene::lighting.
  float ambient = 0.45f;
  float diffuse = 0.55f;
  int cylinder_segments = 32;
  /// Read colour back as RGBA8 (a plain copy on Mesa) and drop alpha on the CPU. false =
  /// glReadPixels(GL_RGB) straight into the result, converted by the driver: same bytes, ≈0.2–0.4 ms
  /// slower per 640×480 frame on Mesa llvmpipe (its generic per-pixel swizzle), see docs/render.md.
  bool rgba_readback = true;
  /// Skip the draw of a primitive whose bounding sphere lies wholly outside the view frustum (outside
  /// one of its six planes, with a 2 px margin at the image borders). Never changes the image: such a
  /// primitive yields no fragment.
  bool cull_outside_frustum = true;
  /// Throw EglError when a frame comes back all black although the background is not (a known
  /// failure of broken EGL setups, docs/design.md §6). Costs one early-exit scan of the image.
  bool check_black_frames = true;
  /// Where the one-line device report goes at creation (GL_VENDOR, GL_RENDERER, ...); empty = stderr.
  std::function<void(const std::string&)> log;
};

enum class RenderOutputs { kRgb, kRgbAndDepth };

/// One rendered frame. Pixel (u, v) = column u, row v, top row first (docs/design.md §3).
struct RenderResult {
  int width = 0, height = 0;
  /// width·height·3 bytes, row-major, RGB8, row v starts at byte 3·width·v.
  std::vector<std::uint8_t> rgb;
  /// width·height metres along the optical axis (optical z), row-major; 0 where nothing was drawn.
  /// Empty when RenderOutputs::kRgb was asked for.
  std::vector<float> depth_m;
};

/// Not thread-safe; one renderer per thread. Several renderers may live in one process (each has its own
/// context and makes it current in render()).
class Renderer {
 public:
  /// Creates the EGL context (EglContext's device order) and uploads the unit meshes and the shader.
  /// Throws EglError (no usable EGL, shader or framebuffer failure) with the remedy in the message.
  static std::unique_ptr<Renderer> create(const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders `scene` seen from `camera` (intrinsics.width × height, the framebuffer is resized when the
  /// size changes) in Scene::lighting's mode; lit with shadows, a depth-only pass into the shadow map
  /// comes first. Throws std::invalid_argument for bad intrinsics, primitive sizes (≤ 0) or lighting
  /// (check_lighting, lighting.h), EglError for GL errors, an incomplete framebuffer or a black frame.
  RenderResult render(const Scene& scene, const Camera& camera,
                      RenderOutputs outputs = RenderOutputs::kRgbAndDepth);

  /// Like render(), into a caller-owned result whose buffers are reused (no allocation in steady state).
  void render_into(const Scene& scene, const Camera& camera, RenderOutputs outputs, RenderResult& out);

  /// The EGL display, GL_VENDOR, GL_RENDERER and GL_VERSION chosen, for logs.
  const EglInfo& info() const { return context_->info(); }

 private:
  /// A lit program (one per shaders::LitVariant) and its uniform locations.
  struct LitProgram {
    unsigned program = 0;
    int u_mvp = -1, u_model = -1, u_rot = -1, u_rgb = -1, u_top_rgb = -1, u_has_top = -1;
    int u_shadow_T_mesh = -1, u_light = -1, u_eye = -1, u_shade = -1, u_shadow_map = -1, u_bias = -1;
  };

  explicit Renderer(const RendererOptions& options);
  void resize(int width, int height);
  void resize_shadow_map(int size);
  const LitProgram& lit_program(const shaders::LitVariant& variant);
  void draw_mesh(const Primitive& p) const;
  void flat_pass(const Scene& scene, const Eigen::Matrix4d& proj_view);
  void shadow_pass(const Scene& scene);
  void lit_pass(const Scene& scene, const Camera& camera, const Eigen::Matrix4d& proj_view, bool shadows);
  void sort_front_to_back(const Scene& scene, const Camera& camera);
  bool shadow_map(const Scene& scene, const Camera& camera);
  void draw(const Scene& scene, const Camera& camera, const Eigen::Matrix4d& proj_view, bool lit,
            bool shadows);
  void read_back(const Intrinsics& k, RenderOutputs outputs, RenderResult& out);

  RendererOptions options_;
  std::unique_ptr<EglContext> context_;
  unsigned program_ = 0, vao_ = 0, vbo_ = 0;
  unsigned fbo_ = 0, color_rb_ = 0, depth_rb_ = 0;
  int fbo_width_ = 0, fbo_height_ = 0;
  int box_first_ = 0, box_count_ = 0, cylinder_first_ = 0, cylinder_count_ = 0;
  int u_mvp_ = -1, u_rot_ = -1, u_rgb_ = -1, u_top_rgb_ = -1, u_has_top_ = -1, u_light_ = -1, u_shade_ = -1;
  LitProgram lit_[16];  // [LitVariant::index()], each compiled at its first use
  unsigned depth_program_ = 0, shadow_fbo_ = 0, shadow_tex_ = 0;
  int u_depth_mvp_ = -1, shadow_size_ = 0;
  ShadowView shadow_;
  std::vector<std::pair<double, std::size_t>> order_;  // draw order: (optical depth, primitive index)
  std::vector<std::uint32_t> rgba_;                    // RGBA8 readback, one word per pixel
};

}  // namespace vsgrasp::render
