// GLSL sources of the renderer's programs (core 3.30): the flat colour pass (today's images), the lit
// pass (per-pixel Lambert + Blinn-Phong, optionally shadowed) and the depth-only shadow pass.
#pragma once

#include <string>

namespace vsgrasp::render::shaders {

/// Flat mode: lighting per vertex, one flat colour per triangle.
std::string flat_vertex();
std::string flat_fragment();

/// Which terms a lit program computes; each leaves out what a scene does not need.
struct LitVariant {
  bool shadows = false;         // shadow-map lookup
  bool specular = false;        // Blinn-Phong term (Lighting::specular · intensity > 0)
  bool point_light = false;     // light direction per fragment (LightType::kPoint)
  bool smooth_normals = false;  // interpolated normals (cylinders); else one per triangle (boxes)
  int index() const {
    return (shadows ? 1 : 0) | (specular ? 2 : 0) | (point_light ? 4 : 0) | (smooth_normals ? 8 : 0);
  }
};

/// Lit mode (scene.h's formula).
std::string lit_vertex(const LitVariant& variant);
std::string lit_fragment(const LitVariant& variant);

/// Shadow pass: positions only, an empty fragment stage (depth is written by the fixed function).
std::string depth_vertex();
std::string depth_fragment();

}  // namespace vsgrasp::render::shaders
