// kShading, step 1: the cube's silhouette by its body chromaticity and, inside it, the top face by
// brightness (light from above: the top is the brightest face), on a Gaussian-smoothed region of interest.
#pragma once

#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string_view>
#include <vector>

#include "perception/blob_ranking.h"
#include "perception/corner_detection.h"
#include "perception/corner_detector_options.h"
#include "perception/image_view.h"

namespace vsgrasp::perception {

/// What segment() found. All images are roi-sized; roi is in image pixels.
struct ShadedSegmentation {
  /// kFound: a top face blob was found (its quad is still to be checked); otherwise why not, with reason.
  FaceStatus status = FaceStatus::kNotFound;
  std::string_view reason;
  cv::Rect roi;
  cv::Mat smoothed;  // CV_32FC3, the smoothed RGB
  /// CV_32F, the smoothed RGB's amount of the object colour in the basis (object colour, white), in grey
  /// levels of brightness along the object colour (a white highlight does not change it)
  cv::Mat brightness;
  cv::Mat silhouette;  // CV_8U, 255 = the cube (its largest blob, holes filled)
  cv::Mat top;         // CV_8U, 255 = the top face (its largest blob, holes filled)
  cv::Mat side_core;   // CV_8U, 255 = silhouette but not top, 3 px or more from either (pure side faces)
  std::vector<cv::Point> top_contour;  // image pixels
  double top_area_px = 0;              // contour area + half its perimeter
  double noise_sigma = 0;              // per-channel noise of the raw image [grey levels], measured
  double smoothed_noise_sigma = 0;     // the same after smoothing
  double top_level = 0;                // the top's brightness (median of the brightest mode)
  double top_threshold = 0;            // brightness threshold that separated the top from the sides
  bool sides_seen = false;             // ≥ 10 silhouette pixels (1 px in from its outline) below it
};

/// Not thread-safe (scratch buffers).
class ShadedFaceSegmenter {
 public:
  /// Throws std::invalid_argument for an object colour that is not chromatic or bad tolerances.
  ShadedFaceSegmenter(const ShadingOptions& shading, int min_area_px, double second_blob_fraction,
                      double min_hole_fraction, int min_hole_px);

  const ShadedSegmentation& segment(const RgbImageView& image);
  /// The silhouette and the noise only (kModel): top, side_core and top_contour stay empty.
  const ShadedSegmentation& segment_silhouette(const RgbImageView& image);
  const ShadedSegmentation& last() const { return seg_; }
  /// Where the face was last seen (image pixels), for the next calls' blob choice (blob_ranking.h).
  void set_focus(const std::optional<BlobFocus>& focus) { focus_ = focus; }
  /// The support's colour (CornerDetectorOptions::support_rgb; zero: no support test).
  void set_support_rgb(const Eigen::Vector3f& rgb) { support_rgb_ = rgb; }

  /// The per-pixel silhouette test on one RGB value (0..255 per channel).
  bool is_object(float r, float g, float b) const;
  /// The occluder test of ShadingOptions on one RGB value.
  bool is_occluder(float r, float g, float b) const;

 private:
  bool silhouette(const RgbImageView& image);
  void coarse_region(const RgbImageView& image);
  bool silhouette_blob();
  void measure_noise(const RgbImageView& image);
  bool split_top(const RgbImageView& image);
  double mask_brightness_histogram();  // split_top's stages
  void threshold_top(double brightness_noise);
  bool top_blob();
  double top_level(double brightness_noise);

  ShadingOptions opt_;
  int min_area_px_;
  double second_blob_fraction_, min_hole_fraction_;
  int min_hole_px_;
  Eigen::Vector3f unit_;              // object_rgb / |object_rgb|
  Eigen::Vector3f dual_;              // RGB → brightness without the white highlight
  Eigen::Vector3f chroma_, to_grey_;  // object chromaticity, and grey − it
  Eigen::Vector3f occluder_chroma_;
  float to_grey_sq_ = 0;
  std::vector<std::uint8_t> coarse_lut_;  // 32×32×32 silhouette classes for the coarse pass
  ShadedSegmentation seg_;
  std::optional<BlobFocus> focus_;
  Eigen::Vector3f support_rgb_ = Eigen::Vector3f::Zero();
  cv::Mat coarse_mask_, labels_, stats_, centroids_, scratch_, eroded_, mask_brightness_;
  std::vector<std::uint16_t> row_sum_;
  std::vector<int> hist_;
  std::vector<double> smooth_;
};

}  // namespace vsgrasp::perception
