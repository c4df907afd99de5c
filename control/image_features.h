// Point features of the classical servo (docs/design.md §9): projection, normalised coordinates, the
// point interaction matrix, the image error of eq. (14), the canonical corner order and a depth estimate.
#pragma once

#include <Eigen/Core>
#include <array>

#include "common/pinhole_camera.h"
#include "perception/corner_measurement.h"

namespace vsgrasp::control {

using perception::kNumCorners;
using Corners2d = std::array<Eigen::Vector2d, kNumCorners>;
/// Four zero vectors (Eigen's default constructor leaves vectors uninitialised).
inline Corners2d zero_corners() {
  Corners2d c;
  for (auto& p : c) p.setZero();
  return c;
}
/// Stacked features [u0 v0 u1 v1 u2 v2 u3 v3] (px) or normalised [x0 y0 ...].
using Features8 = Eigen::Matrix<double, 2 * kNumCorners, 1>;
/// Interaction matrix of one point: 2x6, columns [v_x v_y v_z w_x w_y w_z] of the camera twist.
using PointInteraction = Eigen::Matrix<double, 2, 6>;

// check_intrinsics, normalised and the projection itself: common/pinhole_camera.h (the one camera model).

/// project_optical of p_c (optical frame, z forward, m) for points that must be in front of the camera:
/// throws std::invalid_argument when p_c.z() <= 0.
Eigen::Vector2d project_px(const PinholeIntrinsics& k, const Eigen::Vector3d& p_c);

/// Point interaction matrix in normalised coordinates (docs/design.md §9), x' = L [v; w] for the camera
/// twist (v, w) expressed in the camera frame:
///   Lx = [-1/Z, 0, x/Z, x y, -(1 + x^2), y],  Ly = [0, -1/Z, y/Z, 1 + y^2, -x y, -x].  Z > 0 (m).
PointInteraction point_interaction(double x, double y, double z_m);

/// The same in pixels: diag(fx, fy) L(x, y, Z) with (x, y) = normalised(px). Rows are d(u, v)/dt (px/s).
PointInteraction point_interaction_px(const PinholeIntrinsics& k, const Eigen::Vector2d& px, double z_m);

/// Eq. (14), the one implementation (ibvs, the FIRL adapter, the logs): e = (1/N) sum_i |s_i - s*_i| over
/// the N corners with use[i] (px); NaN when N = 0 (undefined).
double mean_corner_error_px(const Corners2d& s_px, const Corners2d& s_ref_px,
                            const std::array<bool, kNumCorners>& use = {true, true, true, true});

/// Canonical order of four corners as seen in the image (perception::geometry::clockwise_order, the one
/// home of it: perception's detectors emit the same order): order[k] = index of the k-th corner, starting
/// at the corner in the top-left sector around the centroid (angle -135 deg +- 45 deg, v down) and going
/// clockwise on screen (top-left, top-right, bottom-right, bottom-left for an axis-aligned square).
std::array<int, kNumCorners> clockwise_order(const Corners2d& px);

/// Depth of a fronto-parallel square of edge edge_m from its apparent size: Z = sqrt(fx fy) edge_m / mean
/// edge length in px (the four edges of the corners in clockwise order). Exact for a top face parallel to
/// the image plane; throws std::invalid_argument when the corners are degenerate.
double depth_from_apparent_size(const PinholeIntrinsics& k, const Corners2d& px, double edge_m);

}  // namespace vsgrasp::control
