// kModel: sub-pixel points on the silhouette's boundary. Along every edge of a predicted outline, one
// profile per pixel across it on the smoothed image: the silhouette mask's step nearest the prediction
// (within a pixel of the edge: chromaticity, blind to shade), then, twice, the ½ crossing of the colour
// between the colours 2.5 px either side of the current estimate — a symmetric blur leaves it on the
// true edge, whatever lies a few pixels on (the cube's shadow, a thin dark side face, a highlight).
#pragma once

#include <span>
#include <vector>

#include "perception/polygon_geometry.h"
#include "perception/shaded_face_segmenter.h"

namespace vsgrasp::perception {

struct SilhouetteEdgePoints {
  std::vector<geometry::Vec2> px;  // image pixels
  std::vector<double> sigma_px;    // expected error of each point across its edge (noise / slope)
  std::vector<int> edge;           // the outline edge each point was sampled on
  std::vector<int> profiles;       // per outline edge: profiles taken
  std::vector<int> missing;        // per outline edge: profiles without a step (low contrast, no crossing)
};

struct SilhouetteSamplerSettings {
  double half_width_px = 6.0;      // profile reaches ± this across the predicted edge
  double vertex_exclusion_px = 4;  // profiles this close (along the edge) to a vertex are not taken
  double min_contrast = 15.0;      // colour distance across the step below which a profile has none
};

/// Samples the outline `hull` (image pixels, clockwise on screen) on `seg`'s smoothed roi.
void sample_silhouette_edges(const ShadedSegmentation& seg, const std::vector<geometry::Vec2>& hull,
                             const SilhouetteSamplerSettings& settings, SilhouetteEdgePoints& out);

}  // namespace vsgrasp::perception
