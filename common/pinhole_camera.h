// The project's one pinhole camera model (docs/design.md §3), used by the renderer (sim/render), the
// ground-truth projection (sim), perception and control: pixel (u, v) with u right and v down, the centre
// of pixel (i, j) at (i, j); optical frame x right, y down, z forward; u = fx x/z + cx, v = fy y/z + cy.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace vsgrasp {

struct PinholeIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;  // [px]
  int width = 0, height = 0;              // [px]
  double near_m = 0.01, far_m = 5.0;      // clip planes of the renderer's depth range

  /// Square pixels from a vertical field of view: fy = (H/2)/tan(fov/2), cx = (W-1)/2, cy = (H-1)/2.
  /// Throws std::invalid_argument for a fov outside (0, pi) (degrees by mistake) or bad sizes.
  static PinholeIntrinsics from_vertical_fov(int width, int height, double fov_y_rad, double near_m = 0.01,
                                             double far_m = 5.0);
};

/// Usable intrinsics: width, height > 0; fx, fy > 0 and finite; cx, cy finite; 0 < near_m < far_m.
/// Throws std::invalid_argument naming the bad value.
void check_intrinsics(const PinholeIntrinsics& k);

/// (u, v) of a point p_c in the optical frame [m]; empty when it is not in front (z <= 0).
std::optional<Eigen::Vector2d> project_optical(const PinholeIntrinsics& k, const Eigen::Vector3d& p_c);

/// Normalised image coordinates (x/z, y/z) of pixel (u, v).
Eigen::Vector2d normalised(const PinholeIntrinsics& k, const Eigen::Vector2d& uv);

/// True when (u, v) lies at least margin_px inside the pixel-centre rectangle [0, W-1] x [0, H-1].
bool in_image(const PinholeIntrinsics& k, const Eigen::Vector2d& uv, double margin_px = 0.0);

}  // namespace vsgrasp
