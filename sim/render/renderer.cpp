#include "sim/render/renderer.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "sim/render/gl.h"
#include "sim/render/meshes.h"
#include "sim/render/projection.h"
#include "sim/render/shaders.h"

namespace vsgrasp::render {
namespace {

std::string hex(unsigned code) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "0x%04X", code);
  return buf;
}

void check_gl(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR)
    throw EglError(std::string("EGL/GL: ") + where + " raised GL error " + hex(e) +
                   " (the GL driver behind EGL misbehaves). " + egl_remedy());
}

// The bound framebuffer must be complete: EglError naming it (`what` width×height) otherwise.
void check_framebuffer(const char* what, int width, int height) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw EglError(std::string("EGL/GL: ") + what + " " + std::to_string(width) + "x" +
                   std::to_string(height) + " incomplete (glCheckFramebufferStatus " + hex(status) + "). " +
                   egl_remedy());
}

GLuint compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(s, sizeof(log) - 1, nullptr, log);
    glDeleteShader(s);
    throw EglError(std::string("EGL/GL: shader compilation failed on this GL driver: ") + log);
  }
  return s;
}

// Drops the alpha byte of n RGBA8 pixels: dst receives 3n bytes. On little-endian machines a pixel word
// holds R in its low byte, and four words become three per step; Mesa's own GL_RGB readback swizzles
// byte by byte and costs ≈2–4× more on llvmpipe (docs/render.md).
void rgba_to_rgb(const std::uint32_t* src, std::size_t n, std::uint8_t* dst) {
  std::size_t i = 0;
  if constexpr (std::endian::native == std::endian::little) {
    for (; i + 4 <= n; i += 4, src += 4, dst += 12) {
      const std::uint64_t p0 = src[0], p1 = src[1], p2 = src[2], p3 = src[3];
      // bytes 0–7 and 8–11 as two stores from registers (a small array here would go through the stack
      // and stall on store forwarding: 5× slower)
      const std::uint64_t low = (p0 & 0xFFFFFFu) | (p1 & 0xFFFFFFu) << 24 | (p2 & 0xFFFFu) << 48;
      const std::uint32_t high = static_cast<std::uint32_t>(((p2 >> 16) & 0xFFu) | (p3 & 0xFFFFFFu) << 8);
      std::memcpy(dst, &low, 8);
      std::memcpy(dst + 8, &high, 4);
    }
  }
  for (; i < n; ++i, ++src, dst += 3) {
    std::uint8_t bytes[4];
    std::memcpy(bytes, src, 4);  // GL wrote R, G, B, A in memory order
    dst[0] = bytes[0];
    dst[1] = bytes[1];
    dst[2] = bytes[2];
  }
}

GLuint link(const char* vertex, const char* fragment, const char* what) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment);
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    glDeleteProgram(program);
    throw EglError(std::string("EGL/GL: the ") + what + " shader program failed to link on this GL driver");
  }
  return program;
}

// Every primitive's size must be positive (box: edge lengths; cylinder: radius in x, length in z).
void check_primitives(const Scene& scene) {
  for (const Primitive& p : scene.primitives) {
    const bool bad =
        p.shape == Shape::kBox ? !(p.size_m.minCoeff() > 0.0) : !(p.size_m.x() > 0.0 && p.size_m.z() > 0.0);
    if (bad) {
      std::ostringstream msg;
      msg << "Renderer::render: primitive '" << p.name << "' has a non-positive size " << p.size_m.transpose()
          << " (box: edge lengths; cylinder: radius in x, length in z)";
      throw std::invalid_argument(msg.str());
    }
  }
}

// Window depths d of n pixels into optical depths z [m] in place, the background (d = 1) to 0.
// depth_from_window() rewritten without cancellation, z = 2fn / ((f + n) − (2d − 1)(f − n))
// = fn / (n + (1 − d)(f − n)): 1 − d is exact in float for d ≥ 0.5 and every term is positive, so
// float is accurate to a few ulp (≈1e-7 relative), and the branch-free loop vectorises.
void window_to_optical_depth(const Intrinsics& k, float* depth, std::size_t n) {
  const float fn = static_cast<float>(k.far_m * k.near_m), n_m = static_cast<float>(k.near_m),
              f_minus_n = static_cast<float>(k.far_m - k.near_m);
  // (background d = 1 → 0 by masking the bits: a select or a product by a bool is not vectorised by
  // GCC under its default -ftrapping-math; z is finite there, = far)
  for (std::size_t i = 0; i < n; ++i) {
    const float d = depth[i];
    const float z = fn / (n_m + (1.0f - d) * f_minus_n);
    std::uint32_t bits;
    std::memcpy(&bits, &z, 4);
    bits &= 0u - static_cast<std::uint32_t>(d < 1.0f);
    std::memcpy(&depth[i], &bits, 4);
  }
}

bool all_black(const std::vector<std::uint8_t>& rgb) {
  bool any_lit = false;
  for (std::size_t i = 0; i < rgb.size() && !any_lit; ++i) any_lit = rgb[i] != 0;
  return !any_lit;
}

// world_T_mesh: the primitive's pose times the scale of its unit mesh
Eigen::Matrix4d model_matrix(const Primitive& p) {
  Eigen::Vector3d scale = p.size_m;
  if (p.shape == Shape::kCylinder) scale = Eigen::Vector3d(p.size_m.x(), p.size_m.x(), p.size_m.z());
  Eigen::Matrix4d model = p.world_T_shape.matrix();
  model.block<3, 3>(0, 0) = p.world_T_shape.linear() * scale.asDiagonal();
  return model;
}

}  // namespace

std::unique_ptr<Renderer> Renderer::create(const RendererOptions& options) {
  return std::unique_ptr<Renderer>(new Renderer(options));
}

Renderer::Renderer(const RendererOptions& options)
    : options_(options), context_(std::make_unique<EglContext>(options.egl)) {
  const std::string line = "[render] " + context_->info().summary();
  if (options_.log)
    options_.log(line);
  else
    std::cerr << line << "\n";

  // flat shader (the lit and depth programs are built at their first use)
  program_ = link(shaders::flat_vertex().c_str(), shaders::flat_fragment().c_str(), "flat");
  u_mvp_ = glGetUniformLocation(program_, "u_mvp");
  u_rot_ = glGetUniformLocation(program_, "u_rot");
  u_rgb_ = glGetUniformLocation(program_, "u_rgb");
  u_top_rgb_ = glGetUniformLocation(program_, "u_top_rgb");
  u_has_top_ = glGetUniformLocation(program_, "u_has_top");
  u_light_ = glGetUniformLocation(program_, "u_light");
  u_shade_ = glGetUniformLocation(program_, "u_shade");

  // unit meshes, uploaded once
  std::vector<MeshVertex> vertices = unit_box();
  box_first_ = 0;
  box_count_ = static_cast<int>(vertices.size());
  const std::vector<MeshVertex> cyl = unit_cylinder(options_.cylinder_segments);
  cylinder_first_ = box_count_;
  cylinder_count_ = static_cast<int>(cyl.size());
  vertices.insert(vertices.end(), cyl.begin(), cyl.end());
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(MeshVertex), vertices.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<void*>(offsetof(MeshVertex, position)));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<void*>(offsetof(MeshVertex, normal)));
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                        reinterpret_cast<void*>(offsetof(MeshVertex, top)));
  for (GLuint i = 0; i < 3; ++i) glEnableVertexAttribArray(i);
  check_gl("mesh upload");
}

Renderer::~Renderer() {
  try {
    context_->make_current();
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (color_rb_) glDeleteRenderbuffers(1, &color_rb_);
    if (depth_rb_) glDeleteRenderbuffers(1, &depth_rb_);
    if (shadow_fbo_) glDeleteFramebuffers(1, &shadow_fbo_);
    if (shadow_tex_) glDeleteTextures(1, &shadow_tex_);
    if (depth_program_) glDeleteProgram(depth_program_);
    for (const LitProgram& lit : lit_)
      if (lit.program) glDeleteProgram(lit.program);
    if (vbo_) glDeleteBuffers(1, &vbo_);
    if (vao_) glDeleteVertexArrays(1, &vao_);
    if (program_) glDeleteProgram(program_);
  } catch (const EglError&) {
    // the context goes with EglContext's destructor anyway
  }
}

void Renderer::resize(int width, int height) {
  if (fbo_ && width == fbo_width_ && height == fbo_height_) return;
  if (!fbo_) {
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &color_rb_);
    glGenRenderbuffers(1, &depth_rb_);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, color_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
  check_framebuffer("framebuffer", width, height);
  check_gl("framebuffer resize");
  fbo_width_ = width;
  fbo_height_ = height;
}

RenderResult Renderer::render(const Scene& scene, const Camera& camera, RenderOutputs outputs) {
  RenderResult out;
  render_into(scene, camera, outputs, out);
  return out;
}

void Renderer::resize_shadow_map(int size) {
  if (shadow_fbo_ && size == shadow_size_) return;
  if (!shadow_fbo_) {
    glGenFramebuffers(1, &shadow_fbo_);
    glGenTextures(1, &shadow_tex_);
  }
  // depth texture with hardware comparison; GL_LINEAR = 2×2 bilinear PCF
  glBindTexture(GL_TEXTURE_2D, shadow_tex_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, size, size, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  // depth-only framebuffer, no colour attachment
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_tex_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  check_framebuffer("shadow map framebuffer", size, size);
  check_gl("shadow map resize");
  shadow_size_ = size;
}

const Renderer::LitProgram& Renderer::lit_program(const shaders::LitVariant& variant) {
  LitProgram& lit = lit_[variant.index()];
  if (lit.program) return lit;
  const std::string vs = shaders::lit_vertex(variant), fs = shaders::lit_fragment(variant);
  const GLuint program = link(vs.c_str(), fs.c_str(), "lit");
  const auto at = [&](const char* name) { return glGetUniformLocation(program, name); };
  lit.u_mvp = at("u_mvp");
  lit.u_model = at("u_model");
  lit.u_rot = at("u_rot");
  lit.u_rgb = at("u_rgb");
  lit.u_top_rgb = at("u_top_rgb");
  lit.u_has_top = at("u_has_top");
  lit.u_shadow_T_mesh = at("u_shadow_T_mesh");
  lit.u_light = at("u_light");
  lit.u_eye = at("u_eye");
  lit.u_shade = at("u_shade");
  lit.u_shadow_map = at("u_shadow_map");
  lit.u_bias = at("u_bias");
  glUseProgram(program);
  if (lit.u_shadow_map >= 0) glUniform1i(lit.u_shadow_map, 0);  // texture unit 0
  check_gl("lit program");
  lit.program = program;
  return lit;
}

void Renderer::draw_mesh(const Primitive& p) const {
  if (p.shape == Shape::kBox)
    glDrawArrays(GL_TRIANGLES, box_first_, box_count_);
  else
    glDrawArrays(GL_TRIANGLES, cylinder_first_, cylinder_count_);
}

void Renderer::flat_pass(const Scene& scene, const Eigen::Matrix4d& proj_view) {
  glUseProgram(program_);
  glBindVertexArray(vao_);
  const Eigen::Vector3f to_light = (-scene.light_dir.normalized()).cast<float>();
  glUniform3fv(u_light_, 1, to_light.data());
  glUniform2f(u_shade_, options_.ambient, options_.diffuse);
  for (const auto& [depth, index] : order_) {
    const Primitive& p = scene.primitives[index];
    const Eigen::Matrix4f mvp = (proj_view * model_matrix(p)).cast<float>();
    const Eigen::Matrix3f rot = p.world_T_shape.linear().cast<float>();
    glUniformMatrix4fv(u_mvp_, 1, GL_FALSE, mvp.data());  // Eigen is column-major, as GL expects
    glUniformMatrix3fv(u_rot_, 1, GL_FALSE, rot.data());
    glUniform3fv(u_rgb_, 1, p.rgb.data());
    glUniform3fv(u_top_rgb_, 1, p.top_rgb.data());
    glUniform1f(u_has_top_, (p.shape == Shape::kBox && p.has_top_rgb) ? 1.0f : 0.0f);
    draw_mesh(p);
  }
}

// Depth-only pass from the light into the shadow map: front faces (CCW, no y flip here), nearest to the
// light first, pushed back by shadow_slope_bias times their depth slope per texel.
void Renderer::shadow_pass(const Scene& scene) {
  const Lighting& lighting = scene.lighting;
  if (!depth_program_) {
    depth_program_ = link(shaders::depth_vertex().c_str(), shaders::depth_fragment().c_str(), "shadow depth");
    u_depth_mvp_ = glGetUniformLocation(depth_program_, "u_mvp");
  }
  resize_shadow_map(lighting.shadow_map_size);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
  glViewport(0, 0, shadow_size_, shadow_size_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(lighting.shadow_slope_bias, 0.0f);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
  glUseProgram(depth_program_);
  glBindVertexArray(vao_);
  for (std::size_t index : shadow_.casters) {
    const Primitive& p = scene.primitives[index];
    const Eigen::Matrix4f mvp = (shadow_.clip_T_world * model_matrix(p)).cast<float>();
    glUniformMatrix4fv(u_depth_mvp_, 1, GL_FALSE, mvp.data());
    draw_mesh(p);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  check_gl("shadow pass");
}

// Two programs: flat normals for boxes, smooth ones for cylinders; the frame's uniforms go to both.
void Renderer::lit_pass(const Scene& scene, const Camera& camera, const Eigen::Matrix4d& proj_view,
                        bool shadows) {
  const Lighting& lighting = scene.lighting;
  shaders::LitVariant variant;
  variant.shadows = shadows;
  variant.specular = lighting.specular * lighting.intensity > 0.0f;
  variant.point_light = lighting.type == LightType::kPoint;
  const LitProgram* programs[2];  // [0]: boxes, [1]: cylinders
  for (int cylinder = 0; cylinder < 2; ++cylinder) {
    variant.smooth_normals = cylinder == 1;
    programs[cylinder] = &lit_program(variant);
  }
  Eigen::Vector3f light = (-scene.light_dir.normalized()).cast<float>();  // towards the light
  if (variant.point_light) light = lighting.position_m.cast<float>();
  const Eigen::Vector3f eye = camera.world_T_optical.translation().cast<float>();
  const float bias = static_cast<float>(lighting.shadow_bias_m * shadow_.bias_per_m);
  for (const LitProgram* lit : programs) {
    glUseProgram(lit->program);
    glUniform3fv(lit->u_light, 1, light.data());
    glUniform3fv(lit->u_eye, 1, eye.data());
    if (shadows) glUniform1f(lit->u_bias, bias);
  }
  if (shadows) {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, shadow_tex_);
  }
  glBindVertexArray(vao_);
  const LitProgram* current = programs[1];  // in use after the loop above
  for (const auto& [depth, index] : order_) {
    const Primitive& p = scene.primitives[index];
    const LitProgram& lit = *programs[p.shape == Shape::kCylinder ? 1 : 0];
    if (&lit != current) {
      glUseProgram(lit.program);
      current = &lit;
    }
    const Eigen::Matrix4d model = model_matrix(p);
    const Eigen::Matrix4f mvp = (proj_view * model).cast<float>();
    const Eigen::Matrix4f world_T_mesh = model.cast<float>();
    const Eigen::Matrix3f rot = p.world_T_shape.linear().cast<float>();
    glUniformMatrix4fv(lit.u_mvp, 1, GL_FALSE, mvp.data());
    glUniformMatrix4fv(lit.u_model, 1, GL_FALSE, world_T_mesh.data());
    glUniformMatrix3fv(lit.u_rot, 1, GL_FALSE, rot.data());
    if (shadows) {
      const Eigen::Matrix4f shadow_T_mesh = (shadow_.texture_T_world * model).cast<float>();
      glUniformMatrix4fv(lit.u_shadow_T_mesh, 1, GL_FALSE, shadow_T_mesh.data());
    }
    glUniform3fv(lit.u_rgb, 1, p.rgb.data());
    glUniform3fv(lit.u_top_rgb, 1, p.top_rgb.data());
    glUniform1f(lit.u_has_top, (p.shape == Shape::kBox && p.has_top_rgb) ? 1.0f : 0.0f);
    glUniform4f(lit.u_shade, lighting.ambient, lighting.intensity * lighting.diffuse,
                lighting.intensity * lighting.specular * p.specular, lighting.shininess);
    draw_mesh(p);
  }
}

// Front to back (by the optical depth of each primitive's centre), so early depth tests skip the shading
// of what is hidden: the table and tray, drawn last, cost only their visible pixels (primitives wholly
// outside the frustum are left out: they would only cost vertex work).
void Renderer::sort_front_to_back(const Scene& scene, const Camera& camera) {
  const Intrinsics& k = camera.intrinsics;
  const Eigen::Isometry3d optical_T_world = camera.world_T_optical.inverse();
  order_.clear();
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& p = scene.primitives[i];
    const Eigen::Vector3d centre = optical_T_world * p.world_T_shape.translation();
    if (options_.cull_outside_frustum && outside_frustum(centre, bounding_radius(p), k)) continue;
    order_.emplace_back(centre.z(), i);
  }
  std::sort(order_.begin(), order_.end());
}

// The shadow map, fitted independently of cull_outside_frustum (which thus never changes the image);
// false when nothing casts a shadow into the view.
bool Renderer::shadow_map(const Scene& scene, const Camera& camera) {
  shadow_ = fit_shadow_view(scene, camera, scene.lighting.shadow_map_size);
  if (shadow_.empty) return false;
  shadow_pass(scene);
  return true;
}

// The colour and depth pass into the framebuffer, lit or flat.
void Renderer::draw(const Scene& scene, const Camera& camera, const Eigen::Matrix4d& proj_view, bool lit,
                    bool shadows) {
  const Intrinsics& k = camera.intrinsics;
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, k.width, k.height);
  glDisable(GL_MULTISAMPLE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CW);  // CCW meshes, mirrored by flip_y
  const Eigen::Vector3f& bg = scene.background_rgb;
  glClearColor(bg.x(), bg.y(), bg.z(), 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (lit)
    lit_pass(scene, camera, proj_view, shadows);
  else
    flat_pass(scene, proj_view);
}

// Reads back straight into the result (rows already top-first, see flip_y): RGB, and the optical depth
// when asked for.
void Renderer::read_back(const Intrinsics& k, RenderOutputs outputs, RenderResult& out) {
  const int w = k.width, h = k.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  out.width = w;
  out.height = h;
  out.rgb.resize(n * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (options_.rgba_readback) {
    rgba_.resize(n);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data());
    rgba_to_rgb(rgba_.data(), n, out.rgb.data());
  } else {
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, out.rgb.data());
  }
  if (outputs == RenderOutputs::kRgbAndDepth) {
    out.depth_m.resize(n);
    glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, out.depth_m.data());
    window_to_optical_depth(k, out.depth_m.data(), n);
  } else {
    out.depth_m.clear();
  }
}

void Renderer::render_into(const Scene& scene, const Camera& camera, RenderOutputs outputs,
                           RenderResult& out) {
  const Intrinsics& k = camera.intrinsics;
  // docs/design.md §3's projection, with the window's y flipped as well (row 0 of GL memory = image row
  // v = 0), so that glReadPixels writes the image top row first and no CPU flip is needed; the flip
  // mirrors the winding, hence glFrontFace(GL_CW) in draw().
  Eigen::Matrix4d flip_y = Eigen::Matrix4d::Identity();
  flip_y(1, 1) = -1.0;
  const Eigen::Matrix4d proj_view = flip_y * gl_projection(k) * gl_view(camera.world_T_optical);  // checks k
  check_primitives(scene);
  check_lighting(scene);
  const bool lit = scene.lighting.mode == LightingMode::kLit;
  context_->make_current();
  resize(k.width, k.height);
  // draw order, shadow map, colour pass, readback
  sort_front_to_back(scene, camera);
  const bool shadows = lit && scene.lighting.shadows && shadow_map(scene, camera);
  draw(scene, camera, proj_view, lit, shadows);
  read_back(k, outputs, out);
  check_gl("render/readback");
  if (options_.check_black_frames && all_black(out.rgb) && scene.background_rgb.maxCoeff() > 1.0f / 255.0f)
    throw EglError(
        "EGL/GL: the frame came back all black although the background is not (a broken EGL/GL "
        "driver; seen with mismatched vendor libraries). Renderer: " +
        context_->info().summary() + ". " + egl_remedy());
}

}  // namespace vsgrasp::render
