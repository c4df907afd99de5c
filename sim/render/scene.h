// What the renderer draws: a flat list of coloured primitives with world poses, and the cameras.
// Plain data, no Bullet or GL types, so the simulator fills it and tests can build tiny scenes inline.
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
};

struct Scene {
  std::vector<Primitive> primitives;
  Eigen::Vector3f background_rgb = Eigen::Vector3f(0.82f, 0.86f, 0.9f);
  /// Directional light, pointing from the light towards the scene, world frame.
  Eigen::Vector3d light_dir = Eigen::Vector3d(-0.3, -0.2, -1.0).normalized();
};

}  // namespace vsgrasp::render
