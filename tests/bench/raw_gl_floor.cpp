#include "tests/bench/raw_gl_floor.h"

#include <string>

#include "sim/render/gl.h"
#include "tests/bench/bench_timer.h"

namespace vsgrasp::bench {
namespace {

const char* kSceneVertex =
    "#version 330 core\nlayout(location = 0) in vec3 a_pos;\nuniform mat4 u_clip_T_world;\n"
    "void main() { gl_Position = u_clip_T_world * vec4(a_pos, 1.0); }\n";
const char* kFullScreenVertex =
    "#version 330 core\nvoid main() {\n  vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID & 2) * 2 - "
    "1);\n"
    "  gl_Position = vec4(p, 0.5, 1.0);\n}\n";
const char* kConstantFragment =
    "#version 330 core\nout vec4 frag;\nvoid main() { frag = vec4(0.2, 0.6, 0.3, 1.0); }\n";

void check_gl(const char* where) {
  if (const GLenum e = glGetError(); e != GL_NO_ERROR)
    throw render::EglError(std::string("raw GL floor: ") + where + " raised GL error " + std::to_string(e));
}

GLuint link(const char* vertex_source, const char* fragment_source) {
  const GLuint program = glCreateProgram();
  for (auto [type, source] :
       {std::pair{GL_VERTEX_SHADER, vertex_source}, {GL_FRAGMENT_SHADER, fragment_source}}) {
    const GLuint shader = glCreateShader(type);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    glAttachShader(program, shader);
    glDeleteShader(shader);
  }
  glLinkProgram(program);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw render::EglError("raw GL floor: shader program failed to link");
  return program;
}

}  // namespace

RawGlFloor::RawGlFloor(const render::EglOptions& options)
    : context_(std::make_unique<render::EglContext>(options)) {
  context_->make_current();
  scene_program_ = link(kSceneVertex, kConstantFragment);
  full_screen_program_ = link(kFullScreenVertex, kConstantFragment);
  u_clip_T_world_ = glGetUniformLocation(scene_program_, "u_clip_T_world");
  // one buffer of positions for the scene; an attribute-less VAO for the full-screen triangle
  glGenVertexArrays(1, &vao_scene_);
  glGenVertexArrays(1, &vao_empty_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_scene_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glEnableVertexAttribArray(0);
  check_gl("setup");
}

RawGlFloor::~RawGlFloor() {
  try {
    context_->make_current();
    glDeleteFramebuffers(1, &fbo_);
    glDeleteRenderbuffers(2, rb_);
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_scene_);
    glDeleteVertexArrays(1, &vao_empty_);
    glDeleteProgram(scene_program_);
    glDeleteProgram(full_screen_program_);
  } catch (const render::EglError&) {
    // the context goes with EglContext's destructor anyway
  }
}

void RawGlFloor::resize(int width, int height) {
  context_->make_current();
  if (!fbo_) {
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(2, rb_);
  }
  glBindRenderbuffer(GL_RENDERBUFFER, rb_[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, rb_[1]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb_[0]);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb_[1]);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw render::EglError("raw GL floor: framebuffer " + std::to_string(width) + "x" +
                           std::to_string(height) + " incomplete");
  width_ = width;
  height_ = height;
  pixels_.resize(static_cast<std::size_t>(width) * height * 4);
  check_gl("resize");
}

void RawGlFloor::set_triangles(const std::vector<float>& xyz, const Eigen::Matrix4f& clip_T_world) {
  context_->make_current();
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, xyz.size() * sizeof(float), xyz.data(), GL_STATIC_DRAW);
  triangles_ = static_cast<int>(xyz.size() / 9);
  clip_T_world_ = clip_T_world;
  check_gl("set_triangles");
}

double RawGlFloor::ms_per_frame(Mode mode, int frames) {
  context_->make_current();
  // state as the renderer sets it: its FBO, viewport, no MSAA, depth test where the mode draws with it
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
  glDisable(GL_MULTISAMPLE);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  const bool depth = mode == Mode::kFullScreenDepth || mode == Mode::kSceneTriangles;
  depth ? glEnable(GL_DEPTH_TEST) : glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  if (mode == Mode::kSceneTriangles) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CW);
    glUseProgram(scene_program_);
    glUniformMatrix4fv(u_clip_T_world_, 1, GL_FALSE, clip_T_world_.data());
    glBindVertexArray(vao_scene_);
  } else {
    glDisable(GL_CULL_FACE);
    glUseProgram(full_screen_program_);
    glBindVertexArray(vao_empty_);
  }
  // frames: clear, draw, read back
  const double ms = 1e-3 * us_per_call(frames, [&](int i) {
                      glClearColor(0.1f * (i % 7), 0.5f, 0.7f, 1.0f);
                      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                      if (mode == Mode::kFullScreen || mode == Mode::kFullScreenDepth)
                        glDrawArrays(GL_TRIANGLES, 0, 3);
                      if (mode == Mode::kSceneTriangles) glDrawArrays(GL_TRIANGLES, 0, 3 * triangles_);
                      glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels_.data());
                    });
  check_gl("frames");
  return ms;
}

}  // namespace vsgrasp::bench
