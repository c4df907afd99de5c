// Camera maths shared by the renderer and tests: the OpenGL projection and view matrices that match
// docs/design.md §3's pixel convention, and the analytic pinhole projection they must agree with.
#pragma once

#include <Eigen/Geometry>
#include <optional>

#include "sim/render/scene.h"

namespace vsgrasp::render {

// check_intrinsics, project_optical and normalised: common/pinhole_camera.h.

/// OpenGL projection matrix (eye frame → clip) for intrinsics K and an image W×H, docs/design.md §3:
/// P00 = 2fx/W, P11 = 2fy/H, P02 = 1 − 2(cx+0.5)/W, P12 = 2(cy+0.5)/H − 1,
/// P22 = −(f+n)/(f−n), P23 = −2fn/(f−n), P32 = −1. With the rows of glReadPixels flipped, the centre of
/// pixel (i, j) is at (u, v) = (i, j). Throws std::invalid_argument (check_intrinsics).
Eigen::Matrix4d gl_projection(const Intrinsics& k);

/// OpenGL view matrix (world → eye) for a camera whose optical frame (x right, y down, z forward) has
/// world pose world_T_optical; the OpenGL eye frame is x right, y up, looking down −z:
/// V = diag(1, −1, −1, 1) · world_T_optical⁻¹.
Eigen::Matrix4d gl_view(const Eigen::Isometry3d& world_T_optical);

/// The pinhole projection (project_optical) of a world point p_w [m]: (x, y, z) = optical_T_world · p_w.
/// Empty when z ≤ 0 (behind the camera).
std::optional<Eigen::Vector2d> project(const Camera& camera, const Eigen::Vector3d& p_w);

/// Metric depth (optical z [m]) from an OpenGL window depth d ∈ [0, 1] for near n and far f:
/// z = 2fn / ((f+n) − (2d−1)(f−n)).
double depth_from_window(double d, double near_m, double far_m);

}  // namespace vsgrasp::render
