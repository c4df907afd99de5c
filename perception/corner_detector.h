// Finds the four corners of the cube's top face in one RGB image (docs/design.md §1, "perception"):
// colour segmentation → largest blob → convex hull → quadrilateral → sub-pixel edge lines → corners, with
// checks that refuse to invent corners when the face is cut by the image border or occluded.
// CornerMethod::kShading (shaded_corner_detector.h) needs no colour of the top's own.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "perception/blob_ranking.h"
#include "perception/corner_detection.h"
#include "perception/corner_detector_options.h"
#include "perception/image_view.h"
#include "perception/model_corner_detector.h"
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
  /// kModel needs the camera's attitude: throws std::invalid_argument here, use the overload below.
  CornerDetection detect(const RgbImageView& image);
  /// The same with the table's upward normal in the camera's optical frame, as the arm's joint readings
  /// give it (kModel uses it; the other methods ignore it).
  CornerDetection detect(const RgbImageView& image, const Eigen::Vector3d& up_in_camera);

  /// Where the face was last seen (image pixels; e.g. the tracked corners' centre and the face's diagonal),
  /// or nothing: the next calls take the face's blob near it, so that another object of the face's colour
  /// elsewhere in view is neither taken for the face nor for a piece of it (blob_ranking.h).
  void set_focus(const std::optional<BlobFocus>& focus);

  /// The binary face mask of the last detect() call (255 = face colour; kShading: the top face), for
  /// overlays and tests.
  /// (kModel: the silhouette).
  const cv::Mat& last_mask() const {
    return shaded_ ? shaded_->top_mask() : model_ ? model_->silhouette_mask() : mask_;
  }
  /// kShading only (else null): the last call's silhouette, top face and noise estimate.
  /// kModel: the silhouette and the noise estimate.
  const ShadedSegmentation* last_segmentation() const {
    return shaded_ ? &shaded_->segmentation() : model_ ? &model_->segmentation() : nullptr;
  }
  /// kModel only (else null): the last call's fitted cube pose.
  const CuboidFit* last_model_fit() const { return model_ ? &model_->last_fit() : nullptr; }
  const CornerDetectorOptions& options() const { return options_; }

 private:
  /// kTopColour: segmentation → largest blob → hull → quadrilateral → sub-pixel edge lines → corners.
  CornerDetection detect_top_colour(const RgbImageView& image);

  CornerDetectorOptions options_;
  std::vector<std::uint8_t> lut_;  // 32×32×32 colour classes, 255 = face
  cv::Mat mask_;
  std::optional<BlobFocus> focus_;
  std::optional<ShadedCornerDetector> shaded_;  // present for CornerMethod::kShading
  std::optional<ModelCornerDetector> model_;    // present for CornerMethod::kModel
};

}  // namespace vsgrasp::perception
