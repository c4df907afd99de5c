// Ground-truth image features: the cube's top-face corners in the world and projected into a camera.
// For judging, logging and tests only — controllers never see these (docs/design.md §1).
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>

#include "sim/render/scene.h"
#include "sim/world.h"

namespace vsgrasp::sim {

/// The 4 top corners of the cube in the world [m], in the cube's own order:
/// (+x,+y), (-x,+y), (-x,-y), (+x,-y) at +z/2 (counter-clockwise seen from above).
std::array<Eigen::Vector3d, 4> cube_top_corners_world(const World& world);

/// Their projection into `camera` [px]; an entry is empty when the corner is behind the camera.
std::array<std::optional<Eigen::Vector2d>, 4> true_corner_pixels(const World& world,
                                                                 const render::Camera& camera);

}  // namespace vsgrasp::sim
