#include "tests/bench/scene_triangles.h"

#include <algorithm>

#include "sim/render/gl.h"
#include "sim/render/meshes.h"
#include "sim/render/projection.h"

namespace vsgrasp::bench {
namespace {

// Triangles submitted by one render_into of `scene` (the renderer's context is current afterwards).
long long count_triangles(render::Renderer& renderer, const render::Scene& scene,
                          const render::Camera& camera, GLuint query, render::RenderResult& scratch) {
  glBeginQuery(GL_PRIMITIVES_GENERATED, query);
  renderer.render_into(scene, camera, render::RenderOutputs::kRgb, scratch);
  glEndQuery(GL_PRIMITIVES_GENERATED);
  GLuint64 n = 0;
  glGetQueryObjectui64v(query, GL_QUERY_RESULT, &n);
  return static_cast<long long>(n);
}

}  // namespace

SubmittedTriangles submitted_triangles(render::Renderer& renderer, const render::Scene& scene,
                                       const render::Camera& camera) {
  render::RenderResult scratch;
  renderer.render_into(scene, camera, render::RenderOutputs::kRgb, scratch);  // makes its context current
  GLuint query = 0;
  glGenQueries(1, &query);
  SubmittedTriangles out;
  out.total = count_triangles(renderer, scene, camera, query, scratch);
  render::Scene one = scene;
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    one.primitives.assign(1, scene.primitives[i]);
    if (count_triangles(renderer, one, camera, query, scratch) > 0) out.primitives.push_back(i);
  }
  glDeleteQueries(1, &query);
  if (glGetError() != GL_NO_ERROR) throw render::EglError("submitted_triangles: GL error in the query");
  return out;
}

std::vector<float> scene_triangles(const render::Scene& scene, const std::vector<std::size_t>& which,
                                   int cylinder_segments) {
  const std::vector<render::MeshVertex> box = render::unit_box();
  const std::vector<render::MeshVertex> cylinder = render::unit_cylinder(cylinder_segments);
  std::vector<float> xyz;
  for (std::size_t index : which) {
    const render::Primitive& p = scene.primitives.at(index);
    const bool is_box = p.shape == render::Shape::kBox;
    // the renderer's model matrix: pose with its rotation scaled by the size (cylinder: r, r, length)
    const Eigen::Vector3d scale =
        is_box ? p.size_m : Eigen::Vector3d(p.size_m.x(), p.size_m.x(), p.size_m.z());
    Eigen::Matrix4d model = p.world_T_shape.matrix();
    model.block<3, 3>(0, 0) = p.world_T_shape.linear() * scale.asDiagonal();
    for (const render::MeshVertex& v : is_box ? box : cylinder) {
      const Eigen::Vector4d w = model * Eigen::Vector4d(v.position[0], v.position[1], v.position[2], 1.0);
      xyz.insert(xyz.end(),
                 {static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z())});
    }
  }
  return xyz;
}

std::vector<std::size_t> front_to_back(const render::Scene& scene, const render::Camera& camera,
                                       std::vector<std::size_t> which) {
  const Eigen::Isometry3d optical_T_world = camera.world_T_optical.inverse();
  const auto depth = [&](std::size_t i) {
    return (optical_T_world * scene.primitives.at(i).world_T_shape.translation()).z();
  };
  std::stable_sort(which.begin(), which.end(),
                   [&](std::size_t a, std::size_t b) { return depth(a) < depth(b); });
  return which;
}

Eigen::Matrix4f renderer_clip_T_world(const render::Camera& camera) {
  Eigen::Matrix4d flip_y = Eigen::Matrix4d::Identity();
  flip_y(1, 1) = -1.0;
  return (flip_y * render::gl_projection(camera.intrinsics) * render::gl_view(camera.world_T_optical))
      .cast<float>();
}

}  // namespace vsgrasp::bench
