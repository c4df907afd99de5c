// Finds the four corners of the cube's top face in one RGB image (DESIGN.md section 1, "perception"):
// colour segmentation → largest blob → convex hull → quadrilateral → sub-pixel edge lines → corners, with
// checks that refuse to invent corners when the face is cut by the image border or occluded.
// CornerMethod::kShading (shaded_corner_detector.h) needs no colour of the top's own.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "perception/corner_detection.h"
#include "perception/corner_detector_options.h"
#include "perception/image_view.h"
#include "perception/shaded_corner_detector.h"

namespace vsgrasp::perception {

/// Not thread-safe (keeps scratch buffers); one detector per thread. Cost ≈ one pass over the image plus
/// work proportional to the face's perimeter (kShading: plus work proportional to the cube's area).
class CornerDetector {
 public:
  /// Throws std::invalid_argument for tolerances ≤ 0 or a face colour with r + g + b ≤ 0 (kShading: or bad
  /// ShadingOptions).
  explicit CornerDetector(const CornerDetectorOptions& options = {});

  /// Detects the face in `image` (throws std::invalid_argument via RgbImageView::check()). Never throws
  /// for image content: an unusable view is a status (kNotFound, kCutByBorder, kOccluded, kNotAQuad)
  /// with complete = false and no visible corner.
  CornerDetection detect(const RgbImageView& image);

  /// The binary face mask of the last detect() call (255 = face colour; kShading: the top face), for
  /// overlays and tests.
  const cv::Mat& last_mask() const { return shaded_ ? shaded_->top_mask() : mask_; }
  /// kShading only (else null): the last call's silhouette, top face and noise estimate.
  const ShadedSegmentation* last_segmentation() const { return shaded_ ? &shaded_->segmentation() : nullptr; }
  const CornerDetectorOptions& options() const { return options_; }

 private:
  CornerDetectorOptions options_;
  std::vector<std::uint8_t> lut_;  // 32×32×32 colour classes, 255 = face
  cv::Mat mask_;
  std::optional<ShadedCornerDetector> shaded_;  // present for CornerMethod::kShading
};

}  // namespace vsgrasp::perception
