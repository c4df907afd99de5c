#include "sim/ground_truth.h"

#include "sim/render/projection.h"

namespace vsgrasp::sim {

std::array<Eigen::Vector3d, 4> cube_top_corners_world(const World& world) {
  const Eigen::Vector3d half = 0.5 * world.config().cube.size_m;
  const Eigen::Isometry3d pose = world.cube_pose();
  const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
  std::array<Eigen::Vector3d, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = pose * Eigen::Vector3d(sx[i] * half.x(), sy[i] * half.y(), half.z());
  return out;
}

std::array<std::optional<Eigen::Vector2d>, 4> true_corner_pixels(const World& world,
                                                                 const render::Camera& camera) {
  std::array<std::optional<Eigen::Vector2d>, 4> out;
  const auto corners = cube_top_corners_world(world);
  for (int i = 0; i < 4; ++i) out[i] = render::project(camera, corners[i]);
  return out;
}

}  // namespace vsgrasp::sim
