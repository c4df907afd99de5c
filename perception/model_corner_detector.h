// CornerMethod::kModel: the top face's corners of a one-colour cube standing on the table, from its
// silhouette alone. Silhouette by chromaticity (kShading's segmenter) → its pose on the table fitted to
// the silhouette's outline (CuboidView, fit_cuboid_pose) with the camera's attitude the arm knows → the
// outline's sub-pixel boundary (silhouette_edge_sampler) → refit → the fitted cube's top corners, with
// checks that refuse a silhouette the cube alone does not explain (docs/perception.md, "Model method").
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "perception/corner_detection.h"
#include "perception/corner_detector_options.h"
#include "perception/cuboid_pose_fit.h"
#include "perception/image_view.h"
#include "perception/shaded_face_segmenter.h"
#include "perception/silhouette_edge_sampler.h"

namespace vsgrasp::perception {

/// Not thread-safe (scratch buffers).
class ModelCornerDetector {
 public:
  /// Throws std::invalid_argument for bad ShadingOptions, intrinsics or cube size.
  explicit ModelCornerDetector(const CornerDetectorOptions& options);

  /// Same contract as CornerDetector::detect; up_in_camera: the table's upward normal in the optical frame
  /// (from the arm's joint readings). Throws std::invalid_argument for an image of another size than the
  /// intrinsics'.
  CornerDetection detect(const RgbImageView& image, const Eigen::Vector3d& up_in_camera);

  /// Where the face was last seen, for the blob choice of the next calls (blob_ranking.h).
  void set_focus(const std::optional<BlobFocus>& focus) { segmenter_.set_focus(focus); }
  /// The last call's segmentation and, when it got that far, fitted pose (for overlays, tests, logs).
  const ShadedSegmentation& segmentation() const { return segmenter_.last(); }
  const CuboidFit& last_fit() const { return fit_; }
  /// The last call's silhouette at full image size (255 = the cube).
  const cv::Mat& silhouette_mask() const { return mask_; }

 private:
  /// How well the fitted outline explains the last pass's boundary points (outline_support).
  struct OutlineSupport {
    int profiles = 0, unsupported = 0;  // profiles taken, those without a point on the fitted outline
    bool edge_unsupported = false;      // an edge of ≥ 12 profiles with too many unsupported
    double chi = 0;                     // RMS of the supported points' residuals / their σ
  };

  void subsample_contour(std::size_t count);
  CuboidFit initial_fit(const CuboidView& view, double area_px, const geometry::Vec2& centroid);
  bool fit_pose(const CuboidView& view, const ShadedSegmentation& seg, const std::vector<cv::Point>& contour,
                double area_px);
  bool outline_support(const CuboidView& view, OutlineSupport& out);
  bool fitted_top(const CuboidView& view, std::vector<geometry::Vec2>& top) const;

  CornerDetectorOptions options_;
  ShadedFaceSegmenter segmenter_;
  CuboidFit fit_;
  cv::Mat mask_;
  std::vector<geometry::Vec2> contour_, coarse_, hull_;
  SilhouetteEdgePoints points_;
  std::vector<double> sigma_, residual_;
};

}  // namespace vsgrasp::perception
