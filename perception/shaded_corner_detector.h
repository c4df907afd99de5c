// CornerMethod::kShading: the top face's corners of a cube with one body colour, found by what a camera
// sees under light from above: the silhouette by chromaticity, the top face as its brightest region,
// blob → hull → largest quad, sub-pixel edges from grey levels, and checks against cut, occluded or
// not-quad views (docs/perception.md, "Colour-free method").
#pragma once

#include <opencv2/core.hpp>

#include "perception/corner_detection.h"
#include "perception/corner_detector_options.h"
#include "perception/grey_edge_refiner.h"
#include "perception/image_view.h"
#include "perception/shaded_face_segmenter.h"

namespace vsgrasp::perception {

/// Not thread-safe (scratch buffers).
class ShadedCornerDetector {
 public:
  /// Throws std::invalid_argument for bad ShadingOptions (see ShadedFaceSegmenter).
  explicit ShadedCornerDetector(const CornerDetectorOptions& options);

  /// Same contract as CornerDetector::detect (the image is already checked).
  CornerDetection detect(const RgbImageView& image);

  /// Where the face was last seen, for the blob choice of the next calls (blob_ranking.h).
  void set_focus(const std::optional<BlobFocus>& focus) { segmenter_.set_focus(focus); }
  /// The last call's segmentation (roi-sized masks), for overlays, tests and logs.
  const ShadedSegmentation& segmentation() const { return segmenter_.last(); }
  /// The last call's top-face mask at full image size (255 = top face).
  const cv::Mat& top_mask() const { return mask_; }

 private:
  CornerDetectorOptions options_;
  ShadedFaceSegmenter segmenter_;
  GreyEdgeRefiner refiner_;
  cv::Mat mask_;
};

}  // namespace vsgrasp::perception
