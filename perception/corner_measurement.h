// What perception gives the predictor and the controllers each camera frame: the four corners of the cube's
// top face in pixels, with visibility flags and the frame time. Plain data, no ground truth.
#pragma once

#include <Eigen/Core>
#include <array>

namespace vsgrasp::perception {

/// Number of tracked feature points (the four corners of the cube's top face).
inline constexpr int kNumCorners = 4;

/// The corners found in one camera frame.
/// px[i] = (u, v) in pixels, DESIGN.md section 3 (u right, v down, centre of pixel (i, j) at (i, j)).
/// visible[i] = false means corner i was not found in this frame; px[i] is then meaningless.
/// Corner indices must be stable over time (corner i is the same physical corner from frame to frame);
/// which physical corner gets which index is the detector's choice (control/ re-orders them itself).
struct CornerMeasurement {
  double time_s = 0.0;  // frame time, s
  std::array<Eigen::Vector2d, kNumCorners> px{};
  std::array<bool, kNumCorners> visible{};
};

}  // namespace vsgrasp::perception
