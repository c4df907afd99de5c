// kModel: where a box of known size that stands on a horizontal plane appears in the image. The robot
// knows its camera's attitude from its joint readings (the plane's upward normal in the optical frame);
// the box's pose is then four numbers: its top centre on the plane's axes (x, y), the camera's height above
// its top face, and its yaw about the normal. Projection through the one pinhole model (common/).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "common/pinhole_camera.h"
#include "perception/polygon_geometry.h"

namespace vsgrasp::perception {

/// The box's pose relative to the camera: top centre = x·e1 + y·e2 − height·up (optical frame) [m], yaw
/// about up from e1 [rad].
struct CuboidPose {
  double x_m = 0, y_m = 0, height_m = 0.1, yaw_rad = 0;
};

class CuboidView {
 public:
  /// size_m: the box's edge lengths along its own x, y (the top face) and z (height) [m], all > 0;
  /// up_in_camera: the supporting plane's upward normal in the optical frame (normalised here).
  /// Throws std::invalid_argument for bad sizes or a zero / non-finite normal.
  CuboidView(const PinholeIntrinsics& intrinsics, const Eigen::Vector3d& size_m,
             const Eigen::Vector3d& up_in_camera);

  /// Corners in the optical frame: 0–3 the top face (counter-clockwise seen from above), 4–7 below them.
  std::array<Eigen::Vector3d, 8> vertices(const CuboidPose& pose) const;
  /// The eight corners' pixels; false when one lies closer than the near clip plane (or behind).
  bool project(const CuboidPose& pose, std::array<geometry::Vec2, 8>& px) const;
  /// The box's outline in the image (convex hull of the projected corners, clockwise on screen); false
  /// as project().
  bool silhouette(const CuboidPose& pose, std::vector<geometry::Vec2>& hull) const;
  /// The pose whose top centre lies on the ray through pixel `px` at the camera height `height_m`.
  CuboidPose pose_on_ray(const geometry::Vec2& px, double height_m, double yaw_rad) const;

  const PinholeIntrinsics& intrinsics() const { return k_; }
  const Eigen::Vector3d& size_m() const { return size_; }
  const Eigen::Vector3d& up() const { return up_; }

 private:
  PinholeIntrinsics k_;
  Eigen::Vector3d size_, up_, e1_, e2_;
};

namespace geometry {
/// Convex hull of points, clockwise on screen (monotone chain; collinear points dropped).
std::vector<Vec2> convex_hull(std::vector<Vec2> points);
}  // namespace geometry

}  // namespace vsgrasp::perception
