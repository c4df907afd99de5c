// What the renderer draws: a flat list of coloured primitives with world poses, the lighting, and the
// cameras. Plain data, no Bullet or GL types, so the simulator fills it and tests can build tiny scenes
// inline.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "common/pinhole_camera.h"

namespace vsgrasp::render {

/// Pinhole intrinsics in pixels: the project's one camera model (common/pinhole_camera.h).
using Intrinsics = vsgrasp::PinholeIntrinsics;

/// A camera: intrinsics and the pose of its optical frame in the world (world_T_optical).
struct Camera {
  Intrinsics intrinsics;
  Eigen::Isometry3d world_T_optical = Eigen::Isometry3d::Identity();
};

enum class Shape { kBox, kCylinder };

/// One drawable primitive. Box: full edge lengths in size_m (x, y, z of its own frame).
/// Cylinder: radius = size_m.x(), length = size_m.z(), axis along its frame's z (URDF convention).
struct Primitive {
  std::string name;  // body name, for debugging and segmentation masks
  Shape shape = Shape::kBox;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  Eigen::Isometry3d world_T_shape = Eigen::Isometry3d::Identity();
  Eigen::Vector3f rgb = Eigen::Vector3f(0.5f, 0.5f, 0.5f);
  /// Boxes only: a distinct colour for the +z face (the cube's top face), if set.
  bool has_top_rgb = false;
  Eigen::Vector3f top_rgb = Eigen::Vector3f::Zero();
  /// Lit mode only: factor on Lighting::specular for this primitive (0 = matte), ≥ 0.
  float specular = 1.0f;
};

/// kFlat: today's images (per-vertex Lambert, one flat colour per triangle, no shadows, shaded with
/// RendererOptions::ambient/diffuse; Lighting's other fields are ignored). kLit: per-pixel Lambert +
/// Blinn-Phong with Lighting's coefficients, optionally shadowed.
enum class LightingMode { kFlat, kLit };

/// kDirectional: Scene::light_dir. kPoint: Lighting::position_m, no fall-off with distance.
enum class LightType { kDirectional, kPoint };

/// Lit mode (per pixel, world frame, colours linear in [0, 1]):
///   colour = clamp(rgb · ambient + s · intensity · (rgb · diffuse · max(0, n·l)
///                  + specular · Primitive::specular · max(0, n·h)^shininess · [n·l > 0]), 0, 1)
/// with n the surface normal, l the unit vector towards the light, v towards the camera, h = (l + v)/|l + v|,
/// and s ∈ [0, 1] the lit fraction from the shadow map (1 without shadows). Shadow map: a depth-only pass
/// from the light (orthographic for a directional light, fitted to the part of the scene the camera
/// sees; perspective for a point light, fitted to the whole scene), 2×2 bilinear hardware PCF, a depth
/// bias of shadow_bias_m plus shadow_slope_bias times the caster's depth slope per texel
/// (docs/render.md). Bad values throw std::invalid_argument from Renderer::render (check_lighting).
struct Lighting {
  LightingMode mode = LightingMode::kFlat;
  LightType type = LightType::kDirectional;
  Eigen::Vector3d position_m = Eigen::Vector3d(0.4, 0.3, 1.2);  // point light, world frame, finite
  float intensity = 1.0f;                                       // scale on diffuse and specular, ≥ 0
  float ambient = 0.35f;                                        // ≥ 0
  float diffuse = 0.65f;                                        // ≥ 0
  float specular = 0.0f;    // Blinn-Phong strength, ≥ 0 (white highlight; 0 = matte: flat faces uniform)
  float shininess = 32.0f;  // Blinn-Phong exponent, in [1, 10000]
  bool shadows = true;
  int shadow_map_size = 1024;      // texels per side, in [64, 8192]
  float shadow_bias_m = 5e-4f;     // constant depth bias along the light [m], in [0, 1]
  float shadow_slope_bias = 2.0f;  // × the caster's depth slope per texel (glPolygonOffset), in [0, 100]
};

struct Scene {
  std::vector<Primitive> primitives;
  Eigen::Vector3f background_rgb = Eigen::Vector3f(0.82f, 0.86f, 0.9f);
  /// Directional light, pointing from the light towards the scene, world frame.
  /// Both modes; finite and non-zero.
  Eigen::Vector3d light_dir = Eigen::Vector3d(-0.3, -0.2, -1.0).normalized();
  Lighting lighting;
};

}  // namespace vsgrasp::render
