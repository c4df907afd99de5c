// What perception gives the predictor and the controllers each camera frame: the four corners of the cube's
// top face in pixels, with visibility flags and the frame time, and - optional, for the search only - where
// a face-coloured blob was seen when the corners are not all found. Plain data, no ground truth.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>

namespace vsgrasp::perception {

/// Number of tracked feature points (the four corners of the cube's top face).
inline constexpr int kNumCorners = 4;

/// A face-coloured blob that did not give four corners (perception::FaceStatus other than kFound and
/// kNotFound: cut by the image border, occluded, not a quad). Optional: seen = false when the corners are
/// complete, when nothing was found, or when the producer does not fill it (the Kalman predictor and the
/// servo ignore it; the grasp stage's search steers toward it).
struct FaceBlob {
  bool seen = false;
  bool cut_by_border = false;  // the blob touches the image border: the face continues outside
  /// Area centroid of the blob's convex hull, (u, v) in pixels (NaN when !seen).
  Eigen::Vector2d centroid_px = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  double area_px = 0.0;  // pixels of the face colour in the blob (CornerDetection::area_px)
};

/// The corners found in one camera frame.
/// px[i] = (u, v) in pixels, docs/design.md §3 (u right, v down, centre of pixel (i, j) at (i, j)).
/// visible[i] = false means corner i was not found in this frame; px[i] is then meaningless.
/// Corner indices must be stable over time (corner i is the same physical corner from frame to frame);
/// which physical corner gets which index is the detector's choice (control/ re-orders them itself).
struct CornerMeasurement {
  double time_s = 0.0;  // frame time, s
  std::array<Eigen::Vector2d, kNumCorners> px{};
  std::array<bool, kNumCorners> visible{};
  FaceBlob blob{};  // optional partial view (see FaceBlob)
};

}  // namespace vsgrasp::perception
