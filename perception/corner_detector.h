// Finds the four corners of the cube's top face in one RGB image (DESIGN.md section 1, "perception"):
// colour segmentation → largest blob → convex hull → quadrilateral → sub-pixel edge lines → corners, with
// checks that refuse to invent corners when the face is cut by the image border or occluded.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "perception/corner_detection.h"
#include "perception/image_view.h"

namespace vsgrasp::perception {

struct CornerDetectorOptions {
  /// The top face's colour, linear RGB in [0, 1]. Only its chromaticity (r, g, b)/(r + g + b) is used, so
  /// shading that scales all channels alike does not matter. Must differ clearly from the cube's sides,
  /// the tray, the table and the background.
  Eigen::Vector3f face_rgb = Eigen::Vector3f(0.1f, 0.8f, 0.2f);
  /// A pixel belongs to the face when its chromaticity lies within this Euclidean distance of face_rgb's.
  double chroma_tolerance = 0.07;
  /// Pixels with r + g + b below this (0..765) are too dark to judge and count as not-face.
  int min_channel_sum = 40;
  /// Blobs smaller than this [px] are not a face (kNotFound).
  int min_area_px = 50;
  /// A blob reaching within this many pixels of the image edge is cut by the border (kCutByBorder).
  int border_margin_px = 1;
  /// Edge points this close (along the edge) to either end corner are left out of the line fit [px].
  double corner_exclusion_px = 3.0;
  /// Half-width of the window, across the edge, in which the inside→outside transition is looked for [px].
  int search_half_width_px = 3;
  /// Edge fits with an RMS residual above this, or any point farther than max_edge_dev_px, or more than
  /// max_missing_fraction of samples without a transition, mean the outline is not a clean quad (kOccluded).
  /// A clean aliased edge has RMS ≈ 0.29 px (uniform quantisation) and deviations ≤ 0.5 px.
  double max_edge_rms_px = 0.6;
  double max_edge_dev_px = 1.2;
  double max_missing_fraction = 0.1;
  /// Occluder test: pixels probed occluder_probe_px outside each edge whose largest channel is at most
  /// occluder_max_value (0..255) are dark, i.e. a finger; more than max_dark_samples on an edge → kOccluded.
  int occluder_max_value = 60;
  double occluder_probe_px = 2.5;
  int max_dark_samples = 2;
  /// Another face-coloured blob larger than this fraction of the largest means the face is split by
  /// something in front of it (kOccluded).
  double second_blob_fraction = 0.02;
  /// A hole in the face blob counts (kOccluded: something in front of the face) when its area exceeds
  /// this fraction of the face's area, and at least min_hole_px; smaller holes are pixels that sensor
  /// noise pushed out of the face colour. No hole of a noise-free image is below it.
  double min_hole_fraction = 0.002;
  int min_hole_px = 6;
};

/// Not thread-safe (keeps scratch buffers); one detector per thread. Cost ≈ one pass over the image plus
/// work proportional to the face's perimeter.
class CornerDetector {
 public:
  /// Throws std::invalid_argument for tolerances ≤ 0 or a face colour with r + g + b ≤ 0.
  explicit CornerDetector(const CornerDetectorOptions& options = {});

  /// Detects the face in `image` (throws std::invalid_argument via RgbImageView::check()). Never throws
  /// for image content: an unusable view is a status (kNotFound, kCutByBorder, kOccluded, kNotAQuad)
  /// with complete = false and no visible corner.
  CornerDetection detect(const RgbImageView& image);

  /// The binary face mask of the last detect() call (255 = face colour), for overlays and tests.
  const cv::Mat& last_mask() const { return mask_; }
  const CornerDetectorOptions& options() const { return options_; }

 private:
  CornerDetectorOptions options_;
  std::vector<std::uint8_t> lut_;  // 32×32×32 colour classes, 255 = face
  cv::Mat mask_;
};

}  // namespace vsgrasp::perception
