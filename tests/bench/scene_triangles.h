// The renderer's triangles, for the raw-GL floor: which primitives of a scene the renderer submits from a
// camera (measured on the renderer itself with GL_PRIMITIVES_GENERATED, so its frustum culling is not
// rewritten here) and their triangles, from the renderer's own unit meshes posed as it poses them.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "sim/render/renderer.h"

namespace vsgrasp::bench {

/// What one render_into submits to GL.
struct SubmittedTriangles {
  long long total = 0;                  // triangles of the whole scene, one query around render_into
  std::vector<std::size_t> primitives;  // indices of the primitives that submit any (one probe each)
};

/// Probes `renderer` (RenderOutputs::kRgb). Throws render::EglError on GL failures.
SubmittedTriangles submitted_triangles(render::Renderer& renderer, const render::Scene& scene,
                                       const render::Camera& camera);

/// World-frame positions of the triangles of primitives `which` of `scene`: render::unit_box /
/// render::unit_cylinder(cylinder_segments) scaled by each primitive's size and posed by its world_T_shape.
/// 9 floats a triangle.
std::vector<float> scene_triangles(const render::Scene& scene, const std::vector<std::size_t>& which,
                                   int cylinder_segments);

/// `which` sorted front to back by the optical depth of each primitive's centre, the renderer's draw order
/// (early depth tests then skip what is hidden).
std::vector<std::size_t> front_to_back(const render::Scene& scene, const render::Camera& camera,
                                       std::vector<std::size_t> which);

/// World → clip matrix the renderer draws with: flip of y · gl_projection · gl_view.
Eigen::Matrix4f renderer_clip_T_world(const render::Camera& camera);

}  // namespace vsgrasp::bench
