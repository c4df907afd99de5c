// The pinhole camera as perception sees it (DESIGN.md section 3): pixel (u, v), u right, v down, the
// centre of pixel (i, j) at (i, j); optical frame x right, y down, z forward. No simulator types.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace vsgrasp::perception {

struct PinholeCamera {
  double fx = 0, fy = 0, cx = 0, cy = 0;  // [px]
  int width = 0, height = 0;              // [px]

  /// u = fx x/z + cx, v = fy y/z + cy for p_c = (x, y, z) in the optical frame [m]; empty when z ≤ 0.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_c) const {
    if (!(p_c.z() > 0.0)) return std::nullopt;
    return Eigen::Vector2d(fx * p_c.x() / p_c.z() + cx, fy * p_c.y() / p_c.z() + cy);
  }
  /// Normalised image coordinates (x/z, y/z) of pixel (u, v).
  Eigen::Vector2d normalised(const Eigen::Vector2d& uv) const {
    return Eigen::Vector2d((uv.x() - cx) / fx, (uv.y() - cy) / fy);
  }
  /// True when (u, v) lies at least margin_px inside the image's pixel-centre rectangle [0, W−1]×[0, H−1].
  bool in_image(const Eigen::Vector2d& uv, double margin_px = 0.0) const {
    return uv.x() >= margin_px && uv.y() >= margin_px && uv.x() <= width - 1 - margin_px &&
           uv.y() <= height - 1 - margin_px;
  }
};

}  // namespace vsgrasp::perception
