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

namespace vsgrasp::render {
namespace {

// Lighting per vertex and a flat colour per triangle: every face of a box is one exact colour, and the
// fragment stage (the cost on software rasterisers) only writes it.
const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_top;
uniform mat4 u_mvp;
uniform mat3 u_rot;
uniform vec3 u_rgb;
uniform vec3 u_top_rgb;
uniform float u_has_top;
uniform vec3 u_light;  // unit vector towards the light, world frame
uniform vec2 u_shade;  // ambient, diffuse
flat out vec3 v_color;
void main() {
  gl_Position = u_mvp * vec4(a_pos, 1.0);
  vec3 n = normalize(u_rot * a_normal);
  float l = u_shade.x + u_shade.y * max(dot(n, u_light), 0.0);
  vec3 base = (a_top * u_has_top > 0.5) ? u_top_rgb : u_rgb;
  v_color = clamp(base * l, 0.0, 1.0);
}
)";

const char* kFragmentShader = R"(#version 330 core
flat in vec3 v_color;
out vec4 frag;
void main() { frag = vec4(v_color, 1.0); }
)";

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

// Radius of a sphere about the shape frame's origin that holds the whole primitive [m].
double bounding_radius(const Primitive& p) {
  if (p.shape == Shape::kBox) return 0.5 * p.size_m.norm();
  return std::hypot(p.size_m.x(), 0.5 * p.size_m.z());
}

// Whether a sphere (centre c in the optical frame [m], radius r [m]) lies wholly outside one plane of the
// view frustum: near/far at optical z = near_m/far_m, sides through the optical centre at the image
// borders u = −0.5 − m, W − 0.5 + m, v = −0.5 − m, H − 0.5 + m (m = 2 px margin). Conservative: true
// only when no point of the sphere can reach a pixel.
bool outside_frustum(const Eigen::Vector3d& c, double r, const Intrinsics& k) {
  if (c.z() + r < k.near_m || c.z() - r > k.far_m) return true;
  const double m = 2.0;
  // inside the side half-spaces where n·c ≥ 0, e.g. u ≥ −0.5 − m ⇔ fx·x + (cx + 0.5 + m)·z ≥ 0 (z > 0)
  const Eigen::Vector3d normals[4] = {{k.fx, 0.0, k.cx + 0.5 + m},
                                      {-k.fx, 0.0, k.width - 0.5 + m - k.cx},
                                      {0.0, k.fy, k.cy + 0.5 + m},
                                      {0.0, -k.fy, k.height - 0.5 + m - k.cy}};
  for (const Eigen::Vector3d& n : normals)
    if (n.dot(c) < -r * n.norm()) return true;
  return false;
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

  // shader
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) throw EglError("EGL/GL: shader program failed to link on this GL driver");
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
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw EglError("EGL/GL: framebuffer " + std::to_string(width) + "x" + std::to_string(height) +
                   " incomplete (glCheckFramebufferStatus " + hex(status) + "). " + egl_remedy());
  check_gl("framebuffer resize");
  fbo_width_ = width;
  fbo_height_ = height;
}

RenderResult Renderer::render(const Scene& scene, const Camera& camera, RenderOutputs outputs) {
  RenderResult out;
  render_into(scene, camera, outputs, out);
  return out;
}

void Renderer::render_into(const Scene& scene, const Camera& camera, RenderOutputs outputs,
                           RenderResult& out) {
  const Intrinsics& k = camera.intrinsics;
  // DESIGN.md section 3's projection, with the window's y flipped as well (row 0 of GL memory = image row
  // v = 0), so that glReadPixels writes the image top row first and no CPU flip is needed; the flip
  // mirrors the winding, hence glFrontFace(GL_CW) below.
  Eigen::Matrix4d flip_y = Eigen::Matrix4d::Identity();
  flip_y(1, 1) = -1.0;
  const Eigen::Matrix4d proj_view = flip_y * gl_projection(k) * gl_view(camera.world_T_optical);  // checks k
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
  context_->make_current();
  resize(k.width, k.height);

  // draw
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
  glUseProgram(program_);
  glBindVertexArray(vao_);
  const Eigen::Vector3f to_light = (-scene.light_dir.normalized()).cast<float>();
  glUniform3fv(u_light_, 1, to_light.data());
  glUniform2f(u_shade_, options_.ambient, options_.diffuse);
  // front to back (by the optical depth of each primitive's centre), so early depth tests skip the
  // shading of what is hidden: the table and tray, drawn last, cost only their visible pixels
  // (primitives wholly outside the frustum are left out: they would only cost vertex work)
  const Eigen::Isometry3d optical_T_world = camera.world_T_optical.inverse();
  order_.clear();
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const Primitive& p = scene.primitives[i];
    const Eigen::Vector3d centre = optical_T_world * p.world_T_shape.translation();
    if (options_.cull_outside_frustum && outside_frustum(centre, bounding_radius(p), k)) continue;
    order_.emplace_back(centre.z(), i);
  }
  std::sort(order_.begin(), order_.end());
  for (const auto& [depth, index] : order_) {
    const Primitive& p = scene.primitives[index];
    Eigen::Vector3d scale = p.size_m;
    if (p.shape == Shape::kCylinder) scale = Eigen::Vector3d(p.size_m.x(), p.size_m.x(), p.size_m.z());
    Eigen::Matrix4d model = p.world_T_shape.matrix();
    model.block<3, 3>(0, 0) = p.world_T_shape.linear() * scale.asDiagonal();
    const Eigen::Matrix4f mvp = (proj_view * model).cast<float>();
    const Eigen::Matrix3f rot = p.world_T_shape.linear().cast<float>();
    glUniformMatrix4fv(u_mvp_, 1, GL_FALSE, mvp.data());  // Eigen is column-major, as GL expects
    glUniformMatrix3fv(u_rot_, 1, GL_FALSE, rot.data());
    glUniform3fv(u_rgb_, 1, p.rgb.data());
    glUniform3fv(u_top_rgb_, 1, p.top_rgb.data());
    glUniform1f(u_has_top_, (p.shape == Shape::kBox && p.has_top_rgb) ? 1.0f : 0.0f);
    if (p.shape == Shape::kBox)
      glDrawArrays(GL_TRIANGLES, box_first_, box_count_);
    else
      glDrawArrays(GL_TRIANGLES, cylinder_first_, cylinder_count_);
  }

  // read back straight into the result (rows already top-first, see flip_y)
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
    // depth_from_window() rewritten without cancellation, z = 2fn / ((f + n) − (2d − 1)(f − n))
    // = fn / (n + (1 − d)(f − n)): 1 − d is exact in float for d ≥ 0.5 and every term is positive, so
    // float is accurate to a few ulp (≈1e-7 relative), and the branch-free loop vectorises
    const float fn = static_cast<float>(k.far_m * k.near_m), n_m = static_cast<float>(k.near_m),
                f_minus_n = static_cast<float>(k.far_m - k.near_m);
    // (background d = 1 → 0 by masking the bits: a select or a product by a bool is not vectorised by
    // GCC under its default -ftrapping-math; z is finite there, = far)
    float* depth = out.depth_m.data();
    for (std::size_t i = 0; i < n; ++i) {
      const float d = depth[i];
      const float z = fn / (n_m + (1.0f - d) * f_minus_n);
      std::uint32_t bits;
      std::memcpy(&bits, &z, 4);
      bits &= 0u - static_cast<std::uint32_t>(d < 1.0f);
      std::memcpy(&depth[i], &bits, 4);
    }
  } else {
    out.depth_m.clear();
  }
  bool any_lit = false;
  for (std::size_t i = 0; i < out.rgb.size() && !any_lit; ++i) any_lit = out.rgb[i] != 0;
  check_gl("render/readback");
  if (options_.check_black_frames && !any_lit && bg.maxCoeff() > 1.0f / 255.0f)
    throw EglError(
        "EGL/GL: the frame came back all black although the background is not (a broken EGL/GL "
        "driver; seen with mismatched vendor libraries). Renderer: " +
        context_->info().summary() + ". " + egl_remedy());
}

}  // namespace vsgrasp::render
