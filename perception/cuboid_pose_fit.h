// kModel: the box pose (CuboidPose) whose outline best matches points on the observed silhouette's
// boundary — robust (Huber) Levenberg–Marquardt over the four pose numbers, each residual the signed
// distance of a point from the nearest edge of the projected outline.
#pragma once

#include <span>
#include <vector>

#include "perception/cuboid_view.h"

namespace vsgrasp::perception {

struct CuboidFit {
  CuboidPose pose;
  bool ok = false;    // the outline could be projected at every step and the fit converged to a pose
  double cost = 0;    // Σ Huber ρ(r / σ) at the end
  double rms_px = 0;  // RMS residual of the inliers (|r| ≤ huber_k σ) [px]
  int inliers = 0;    // points with |r| ≤ huber_k σ
  int iterations = 0;
};

struct CuboidFitSettings {
  double huber_k = 1.5;  // residuals beyond huber_k σ weigh linearly (a notch, a stray pixel)
  int max_iterations = 20;
  double converged_m = 1e-6, converged_rad = 1e-5;  // a smaller accepted step ends the fit
};

/// The signed distance of each point from the nearest edge of the outline (> 0 outside) [px]; and, when
/// `edge` is given, that edge's index (edge i = hull[i] → hull[i + 1]).
void outline_residuals(const std::vector<geometry::Vec2>& hull, std::span<const geometry::Vec2> pts,
                       std::vector<double>& r, std::vector<int>* edge = nullptr);

/// Fits the pose from `start`; sigma[i] is point i's expected error [px] (empty: 1 px for all).
CuboidFit fit_cuboid_pose(const CuboidView& view, std::span<const geometry::Vec2> pts,
                          std::span<const double> sigma, const CuboidPose& start,
                          const CuboidFitSettings& settings = {});

}  // namespace vsgrasp::perception
