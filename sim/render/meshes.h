// Unit meshes the renderer scales per primitive: a box [−0.5, 0.5]³ and a cylinder of radius 1 and
// length 1 along z (centred), as non-indexed triangle lists, counter-clockwise seen from outside.
#pragma once

#include <vector>

namespace vsgrasp::render {

/// Interleaved vertex: position (unit mesh frame), outward normal, and 1 on the box's +z face (else 0).
struct MeshVertex {
  float position[3];
  float normal[3];
  float top;
};

/// 12 triangles (36 vertices), flat normals; the +z face's vertices carry top = 1.
std::vector<MeshVertex> unit_box();

/// `segments` side quads with smooth normals plus two flat caps: 12·segments vertices. segments ≥ 3,
/// else std::invalid_argument.
std::vector<MeshVertex> unit_cylinder(int segments);

}  // namespace vsgrasp::render
