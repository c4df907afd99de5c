#include "sim/render/meshes.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace vsgrasp::render {
namespace {

MeshVertex vertex(float x, float y, float z, float nx, float ny, float nz, float top = 0.f) {
  return MeshVertex{{x, y, z}, {nx, ny, nz}, top};
}

}  // namespace

std::vector<MeshVertex> unit_box() {
  std::vector<MeshVertex> v;
  v.reserve(36);
  // each face: axis a, sign s; corners ordered counter-clockwise seen from outside (along +normal)
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;  // (u, w, axis) is right-handed
      float corner[4][3];
      const float su[4] = {-0.5f, 0.5f, 0.5f, -0.5f}, sw[4] = {-0.5f, -0.5f, 0.5f, 0.5f};
      for (int k = 0; k < 4; ++k) {
        corner[k][axis] = 0.5f * sign;
        corner[k][u] = su[k];
        corner[k][w] = sign > 0 ? sw[k] : -sw[k];  // mirror to keep CCW for the −normal face
      }
      float n[3] = {0, 0, 0};
      n[axis] = static_cast<float>(sign);
      const float top = (axis == 2 && sign > 0) ? 1.f : 0.f;
      for (int k : {0, 1, 2, 0, 2, 3})
        v.push_back(vertex(corner[k][0], corner[k][1], corner[k][2], n[0], n[1], n[2], top));
    }
  }
  return v;
}

std::vector<MeshVertex> unit_cylinder(int segments) {
  if (segments < 3)
    throw std::invalid_argument("render::unit_cylinder: segments must be >= 3, got " +
                                std::to_string(segments));
  std::vector<MeshVertex> v;
  v.reserve(12 * segments);
  const float h = 0.5f;
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / segments, a1 = 2.0 * std::numbers::pi * (i + 1) / segments;
    const float c0 = std::cos(a0), s0 = std::sin(a0), c1 = std::cos(a1), s1 = std::sin(a1);
    // side quad
    v.push_back(vertex(c0, s0, -h, c0, s0, 0));
    v.push_back(vertex(c1, s1, -h, c1, s1, 0));
    v.push_back(vertex(c1, s1, h, c1, s1, 0));
    v.push_back(vertex(c0, s0, -h, c0, s0, 0));
    v.push_back(vertex(c1, s1, h, c1, s1, 0));
    v.push_back(vertex(c0, s0, h, c0, s0, 0));
    // caps
    v.push_back(vertex(0, 0, h, 0, 0, 1));
    v.push_back(vertex(c0, s0, h, 0, 0, 1));
    v.push_back(vertex(c1, s1, h, 0, 0, 1));
    v.push_back(vertex(0, 0, -h, 0, 0, -1));
    v.push_back(vertex(c1, s1, -h, 0, 0, -1));
    v.push_back(vertex(c0, s0, -h, 0, 0, -1));
  }
  return v;
}

}  // namespace vsgrasp::render
