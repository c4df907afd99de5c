// The steps the corner detectors (CornerDetector's kTopColour, ShadedCornerDetector, ModelCornerDetector)
// share: the result before any check, the segmenter's verdict, the blob's hull as the outline, the border
// checks, the initial quadrilateral, the refusal of a view and the found corners in the canonical order.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <span>
#include <string_view>
#include <vector>

#include "perception/corner_detection.h"
#include "perception/image_view.h"
#include "perception/polygon_geometry.h"
#include "perception/shaded_face_segmenter.h"

namespace vsgrasp::perception {

/// The result before any check (no corner visible, pixels NaN, kNotFound), and `mask` at the image's
/// size, cleared to 0.
CornerDetection start_detection(const RgbImageView& image, cv::Mat& mask);

/// Refuses the view: det's status and reason. Returns true, for the checks that answer whether they
/// refused (`if (...) return refuse(det, ...);`).
inline bool refuse(CornerDetection& det, FaceStatus status, std::string_view reason) {
  det.status = status;
  det.reason = reason;
  return true;
}
/// The same as the result of a detect(): `return refused(std::move(det), ...);`.
inline CornerDetection refused(CornerDetection det, FaceStatus status, std::string_view reason) {
  refuse(det, status, reason);
  return det;
}

/// The segmenter's verdict into det (status and reason); when it found the blob, roi_mask (roi-sized)
/// pasted into the full-size mask at seg.roi. Returns whether it found the blob.
bool take_segmentation(const ShadedSegmentation& seg, const cv::Mat& roi_mask, cv::Mat& mask,
                       CornerDetection& det);

/// A blob contour's convex hull, clockwise on screen (the detection's outline).
std::vector<geometry::Vec2> clockwise_hull(const std::vector<cv::Point>& contour);

/// Refuses (kCutByBorder) a blob whose bounding box comes closer than margin_px to the image's border:
/// the face may continue outside. Returns whether it refused.
bool refuse_cut_by_border(const std::vector<cv::Point>& contour, const RgbImageView& image, int margin_px,
                          CornerDetection& det);

/// Refuses (kCutByBorder) corners of which one lies outside the pixel-centre rectangle
/// [0, W − 1] × [0, H − 1]. Returns whether it refused.
bool refuse_corner_outside(std::span<const geometry::Vec2> corners, const RgbImageView& image,
                           CornerDetection& det);

/// The hull's largest quadrilateral (clockwise on screen) into quad; refuses (kNotAQuad, false) a hull of
/// fewer than 4 vertices or a quad edge shorter than 2 corner_exclusion_px + 4.
bool initial_quad(const std::vector<geometry::Vec2>& hull, double corner_exclusion_px,
                  std::vector<geometry::Vec2>& quad, CornerDetection& det);

/// A value per edge e of the quad (edge_qualities, residuals for report_corners): of(edges[e]).
template <class Edge, class Of>
std::array<double, 4> per_edge(const std::array<Edge, 4>& edges, Of of) {
  std::array<double, 4> out{};
  for (int e = 0; e < 4; ++e) out[e] = of(edges[e]);
  return out;
}

/// The found result: the quad's corners (clockwise on screen) in the canonical order, from the top-left
/// sector's corner (geometry::first_corner); corner k's confidence the lower edge_quality of its two edges,
/// edge_rms_px[k] the edge from it to the next; complete, kFound, no reason. Edge e runs quad[e] → quad[e+1].
void report_corners(std::span<const geometry::Vec2> quad, const std::array<double, 4>& edge_quality,
                    const std::array<double, 4>& edge_rms_px, CornerDetection& det);

}  // namespace vsgrasp::perception
