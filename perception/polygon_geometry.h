// Plane geometry shared by the corner detectors: polygon orientation, the largest quadrilateral on a
// convex hull, total-least-squares edge lines and their intersections. Pixel coordinates (u right, v down).
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

namespace vsgrasp::perception::geometry {

using Vec2 = Eigen::Vector2d;

inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Shoelace area; > 0 means clockwise on screen (u right, v down).
double signed_area(const std::vector<Vec2>& p);

/// The largest-area quadrilateral with vertices among a convex polygon's (clockwise on screen), O(n²).
/// Polygons with at most four vertices are returned as they are.
std::vector<Vec2> max_area_quad(const std::vector<Vec2>& p);

struct EdgeFit {
  Vec2 point = Vec2::Zero();  // a point on the line (centroid of the edge points)
  Vec2 dir = Vec2::UnitX();   // unit direction
  double rms_px = 0, max_dev_px = 0;
  int points = 0, missing = 0;
};

/// Total least squares line through `pts` (at least two): centroid and principal direction, oriented
/// like fit.dir on entry; fills rms_px, max_dev_px and points.
void fit_line(const std::vector<Vec2>& pts, EdgeFit& fit);

/// The project's one canonical order of four corners seen in the image (perception's output order and
/// control's matching to s*): order[k] = index of the k-th corner, starting at the corner in the top-left
/// sector around the centroid (angle −135° ± 45°, v down) and going clockwise on screen (top-left,
/// top-right, bottom-right, bottom-left for an axis-aligned square).
std::array<int, 4> clockwise_order(const std::array<Vec2, 4>& px);
/// Where the detectors' corner order starts on a clockwise-on-screen quad: clockwise_order's first
/// corner; corners k = first, first + 1, ... are then clockwise.
int first_corner(const Vec2* quad);

/// The intersection of two fitted lines; false when they are (nearly) parallel.
bool intersect(const EdgeFit& a, const EdgeFit& b, Vec2& out);

}  // namespace vsgrasp::perception::geometry
