// The result of looking for the cube's top face in one image: four corners with per-corner visibility and
// confidence, and why the set is incomplete when it is.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string_view>
#include <vector>

#include "common/enum_names.h"

namespace vsgrasp::perception {

enum class FaceStatus {
  kFound,        // all four corners found, the face is a clean quadrilateral
  kNotFound,     // no blob of the face colour large enough
  kCutByBorder,  // the face touches the image border: its true corners may lie outside
  kOccluded,     // the face's outline is not a clean quad (something in front: a finger), or it has holes
  kNotAQuad,     // too small or degenerate to fit four edges
};

inline constexpr EnumNames<FaceStatus, 5> kFaceStatusNames{"face status",
                                                           {{{FaceStatus::kFound, "found"},
                                                             {FaceStatus::kNotFound, "not_found"},
                                                             {FaceStatus::kCutByBorder, "cut_by_border"},
                                                             {FaceStatus::kOccluded, "occluded"},
                                                             {FaceStatus::kNotAQuad, "not_a_quad"}}}};

std::string_view to_string(FaceStatus status);

struct CornerDetection {
  /// Corner pixels (u, v). From CornerDetector: the canonical order (geometry::clockwise_order): clockwise
  /// on screen (u right, v down), starting at the corner in the top-left sector around the centroid. From
  /// CornerTracker: by identity (see there).
  /// NaN where !visible[k].
  std::array<Eigen::Vector2d, 4> px;
  std::array<bool, 4> visible{false, false, false, false};
  /// In [0, 1]: falls with the residual of the two edge fits that meet at the corner and with few support
  /// points; 0 where not visible.
  std::array<double, 4> confidence{0, 0, 0, 0};
  /// All four corners visible; the only case in which px may be used as a set.
  bool complete = false;
  FaceStatus status = FaceStatus::kNotFound;
  /// The face blob's convex hull in pixels (for overlays and logs; present whenever a blob was found).
  std::vector<Eigen::Vector2d> outline;
  /// Root-mean-square distance of the edge points from their fitted lines, per edge k (corner k → k+1) [px].
  std::array<double, 4> edge_rms_px{0, 0, 0, 0};
  int area_px = 0;  // pixels of the face colour in the chosen blob (contour area + half its perimeter)
  /// Which check decided a status other than kFound (a static string, for logs), e.g. "edge residual".
  std::string_view reason;
};

}  // namespace vsgrasp::perception
