#include "sim/render/shaders.h"

namespace vsgrasp::render::shaders {
namespace {

// Every program's first line: GLSL core 3.30.
const char* const kVersion = "#version 330 core\n";

// The flat and lit vertex stages' inputs: the unit meshes' attributes (MeshVertex) and the
// model-view-projection.
const char* const kMeshInputs = R"(layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_top;
uniform mat4 u_mvp;
)";

// Lighting per vertex and a flat colour per triangle: every face of a box is one exact colour, and the
// fragment stage (the cost on software rasterisers) only writes it.
const char* const kFlatVertex = R"(uniform mat3 u_rot;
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

const char* const kFlatFragment = R"(flat in vec3 v_color;
out vec4 frag;
void main() { frag = vec4(v_color, 1.0); }
)";

// Variants by #define: SHADOWS (shadow-map lookup), SPECULAR (Blinn-Phong term), POINT_LIGHT (light
// direction per fragment), SMOOTH_NORMALS (interpolated normals, for cylinders; a box face's normal is
// one flat value). The lit programs' preamble, after those: the world position is interpolated only where
// SPECULAR or POINT_LIGHT needs it; NORMAL qualifies the interpolated normal.
const char* const kLitPreamble = R"(
#if defined(SPECULAR) || defined(POINT_LIGHT)
#define WORLD_POSITION 1
#endif
#ifdef SMOOTH_NORMALS
#define NORMAL
#else
#define NORMAL flat
#endif
)";

// u_model: world_T_mesh (scale included); u_rot: its rotation (normals: the unit meshes' normals are
// axis-aligned or radial, which the per-axis scales of boxes and cylinders keep); u_shadow_T_mesh:
// (u, v, window depth, 1)·w of the light's shadow map.
const char* const kLitVertex = R"(uniform mat4 u_model;
uniform mat3 u_rot;
uniform vec3 u_rgb;
uniform vec3 u_top_rgb;
uniform float u_has_top;
NORMAL out vec3 v_normal;
flat out vec3 v_base;
#ifdef WORLD_POSITION
out vec3 v_world;
#endif
#ifdef SHADOWS
uniform mat4 u_shadow_T_mesh;
out vec4 v_shadow;
#endif
void main() {
  vec4 p = vec4(a_pos, 1.0);
  gl_Position = u_mvp * p;
  v_normal = u_rot * a_normal;
  v_base = (a_top * u_has_top > 0.5) ? u_top_rgb : u_rgb;
#ifdef WORLD_POSITION
  v_world = (u_model * p).xyz;
#endif
#ifdef SHADOWS
  v_shadow = u_shadow_T_mesh * p;
#endif
}
)";

// u_light: unit vector towards a directional light, or a point light's position; u_shade: ambient,
// intensity·diffuse, intensity·specular·Primitive::specular, shininess. Shadow: lit fraction from a 2×2
// bilinear depth compare; u_bias / w² is the constant bias in window depth (w = 1 for the orthographic
// map, the distance along the light's axis for the perspective one); outside the map = lit.
const char* const kLitFragment = R"(NORMAL in vec3 v_normal;
flat in vec3 v_base;
#ifdef WORLD_POSITION
in vec3 v_world;
#endif
uniform vec3 u_light;
uniform vec3 u_eye;
uniform vec4 u_shade;
#ifdef SHADOWS
in vec4 v_shadow;
uniform sampler2DShadow u_shadow_map;
uniform float u_bias;
#endif
out vec4 frag;
void main() {
  vec3 n = normalize(v_normal);
#ifdef POINT_LIGHT
  vec3 l = normalize(u_light - v_world);
#else
  vec3 l = u_light;
#endif
  float ndl = dot(n, l);
  float lit = ndl > 0.0 ? 1.0 : 0.0;
#ifdef SHADOWS
  vec3 s = v_shadow.xyz / v_shadow.w;
  bool inside = v_shadow.w > 0.0 && all(greaterThanEqual(s, vec3(0.0))) && all(lessThanEqual(s, vec3(1.0)));
  s.z -= u_bias / (v_shadow.w * v_shadow.w);
  if (inside) lit *= textureLod(u_shadow_map, s, 0.0);
#endif
  vec3 c = v_base * (u_shade.x + lit * u_shade.y * max(ndl, 0.0));
#ifdef SPECULAR
  vec3 h = normalize(l + normalize(u_eye - v_world));
  c += vec3(lit * u_shade.z * pow(max(dot(n, h), 0.0), u_shade.w));
#endif
  frag = vec4(clamp(c, 0.0, 1.0), 1.0);
}
)";

const char* const kDepthVertex = R"(layout(location = 0) in vec3 a_pos;
uniform mat4 u_mvp;
void main() { gl_Position = u_mvp * vec4(a_pos, 1.0); }
)";

const char* const kDepthFragment = R"(void main() {}
)";

// The lit programs' first lines: the version, the variant's #defines, the preamble.
std::string lit_header(const LitVariant& variant) {
  std::string s = kVersion;
  if (variant.shadows) s += "#define SHADOWS 1\n";
  if (variant.specular) s += "#define SPECULAR 1\n";
  if (variant.point_light) s += "#define POINT_LIGHT 1\n";
  if (variant.smooth_normals) s += "#define SMOOTH_NORMALS 1\n";
  s += kLitPreamble;
  return s;
}

}  // namespace

std::string flat_vertex() { return std::string(kVersion) + kMeshInputs + kFlatVertex; }
std::string flat_fragment() { return std::string(kVersion) + kFlatFragment; }
std::string lit_vertex(const LitVariant& variant) { return lit_header(variant) + kMeshInputs + kLitVertex; }
std::string lit_fragment(const LitVariant& variant) { return lit_header(variant) + kLitFragment; }
std::string depth_vertex() { return std::string(kVersion) + kDepthVertex; }
std::string depth_fragment() { return std::string(kVersion) + kDepthFragment; }

}  // namespace vsgrasp::render::shaders
