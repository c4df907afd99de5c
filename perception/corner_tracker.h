// Keeps each physical corner's index from frame to frame. The detector orders corners by where they are in
// the image (the canonical order: clockwise on screen from the top-left sector's corner), which jumps by
// one whenever the face turns past a
// corner; the tracker undoes those jumps by matching to the previous frame (or to a prediction).
#pragma once

#include <array>
#include <optional>

#include "perception/blob_ranking.h"
#include "perception/corner_detection.h"

namespace vsgrasp::perception {

struct CornerTrackerOptions {
  /// After this many frames in a row without a complete detection the identities are forgotten and the
  /// next complete detection starts again in the canonical order.
  int max_lost_frames = 25;
};

/// Identity rule: both the detection and the reference are clockwise on screen, so the only freedom is a
/// cyclic shift s ∈ {0, 1, 2, 3}; the tracker picks the s minimising Σ_k ‖det[(k+s) mod 4] − ref[k]‖².
/// This is unambiguous while the face turns less than 45° in the image between the reference and the
/// frame. Canonical order (first frame, or after a reset): the detector's, i.e. corner 0 is the one in the
/// top-left sector around the centroid, then clockwise on screen (geometry::clockwise_order). Reflections
/// cannot occur (a face seen from its front is never mirrored).
class CornerTracker {
 public:
  explicit CornerTracker(const CornerTrackerOptions& options = {}) : options_(options) {}

  /// Returns `detection` with corners (px, visible, confidence, edge_rms_px) renumbered by identity.
  /// `predicted`, when given (e.g. the Kalman prediction of this frame's corners, by identity), is the
  /// reference instead of the last complete frame. Incomplete detections pass through unchanged (their
  /// corners are not visible) and count as lost frames.
  CornerDetection update(const CornerDetection& detection,
                         const std::optional<std::array<Eigen::Vector2d, 4>>& predicted = std::nullopt);

  /// Forgets the identities.
  void reset();
  bool has_reference() const { return has_reference_; }
  /// The last complete detection's corners by identity (meaningful while has_reference()).
  const std::array<Eigen::Vector2d, 4>& reference() const { return reference_; }
  int lost_frames() const { return lost_frames_; }
  /// The cyclic shift applied to the last complete detection.
  int last_shift() const { return last_shift_; }

 private:
  CornerTrackerOptions options_;
  bool has_reference_ = false;
  std::array<Eigen::Vector2d, 4> reference_;
  int lost_frames_ = 0;
  int last_shift_ = 0;
};

/// Where the tracked face was last seen, for CornerDetector::set_focus: the centre of the reference
/// corners and the face's longer diagonal as the radius; nothing without a reference.
std::optional<BlobFocus> face_focus(const CornerTracker& tracker);

}  // namespace vsgrasp::perception
