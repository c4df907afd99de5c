// Options of CornerDetector: which method finds the top face, and each method's thresholds. Defaults are
// tuned for the project's scenes (docs/perception.md).
#pragma once

#include <Eigen/Core>

#include "common/pinhole_camera.h"

namespace vsgrasp::perception {

enum class CornerMethod {
  /// The top face has a colour of its own (face_rgb): chromaticity segmentation, sub-pixel edges from the
  /// binary mask. Flat-shaded, low-noise images.
  kTopColour,
  /// The cube has one body colour (ShadingOptions::object_rgb) on all faces; light from above makes the
  /// top brighter than the sides. Silhouette by chromaticity, top face by brightness, sub-pixel edges from
  /// grey levels. Lit, noisy, blurred images.
  kShading,
  /// The cube has one body colour; its pose on the table is fitted to its silhouette (chromaticity, as
  /// kShading's) with the camera's attitude from the arm's joint readings and the cube's known size, and
  /// the top corners are the fitted cube's. Needs no shading contrast: survives shadows on the cube.
  kModel,
};

/// kShading's options. Brightness = a pixel's amount of the object colour in the basis (object colour,
/// white), in grey levels along the object colour: shading scales it, a white highlight does not change
/// it. σ = the per-channel noise, measured in each image (after smoothing where so stated).
struct ShadingOptions {
  /// The cube's body colour as it appears in the image up to shading (linear RGB in [0, 1], i.e. the
  /// colour the renderer multiplies by the light). Only its chromaticity is used; it must be chromatic
  /// (not grey, not near the tray's or table's chromaticity).
  Eigen::Vector3f object_rgb = Eigen::Vector3f(0.8f, 0.15f, 0.1f);
  /// Silhouette test (dichromatic model: body colour plus a white highlight): a pixel is the object's when
  /// its chromaticity lies within chroma_tolerance of the segment from object_rgb's chromaticity towards
  /// grey, at most max_whitening of the way to grey, and its r + g + b ≥ min_channel_sum (0..765).
  double chroma_tolerance = 0.12;
  double max_whitening = 0.6;
  int min_channel_sum = 40;
  /// Gaussian smoothing of the region of interest before everything else [px]; the brightness that
  /// separates the top from the sides is smoothed on to mask_smoothing_sigma_px in all (less noise, so a
  /// lower threshold; the mask only seeds the quad).
  double smoothing_sigma_px = 1.0;
  double mask_smoothing_sigma_px = 2.0;
  /// Assumption: the top is brighter than every visible side by at least this [grey levels of the
  /// specular-free brightness]; the top face is the silhouette's pixels at most max(min_face_contrast /
  /// 2, 3 σ_mask) below the top's brightness (σ_mask: the mask brightness's noise) or with a saturated
  /// channel. Sides dimmer by less merge with the top.
  double min_face_contrast = 12.0;
  /// Sub-pixel edges: grey-level profiles across each edge, ±search_half_width_px around the current
  /// line (4 px more in the first of the two passes); the inside colour is the two samples farthest inside,
  /// the outside colour the background's 3–4 px beyond where the profile leaves the silhouette.
  int search_half_width_px = 6;
  /// Edge samples this close (along the edge) to either corner are left out of the line fit [px].
  double corner_exclusion_px = 5.0;
  /// A profile whose top colour and the colour right beyond it (a side face's or the background's) are
  /// closer than max(min_edge_contrast, 4 σ_smoothed) [grey levels] has no usable step (missing).
  double min_edge_contrast = 8.0;
  /// An edge point is an outlier when its distance from the line exceeds max(min_outlier_px,
  /// outlier_sigma · its expected noise); more than max_outlier_fraction of outliers, a normalised
  /// residual (RMS of distance / expected noise, outliers left out) above max_edge_chi, or more than
  /// max_missing_fraction of profiles without a transition mean the outline is no clean quad
  /// (kOccluded). Expected noise of a point = smoothed noise / profile slope, plus model_error_px.
  double min_outlier_px = 1.0;
  double outlier_sigma = 4.0;
  double max_outlier_fraction = 0.05;
  double max_edge_chi = 2.5;
  double model_error_px = 0.15;
  double max_missing_fraction = 0.15;
  /// A single blurred step is symmetric about its ½ crossing: the top's fraction f(x − 3) + f(x + 3) = 1.
  /// A median departure of more than this on an edge with no side face unmixed means a band lies between
  /// the top and the edge found: a side face too close to the top's brightness, left in (kNotAQuad).
  double max_edge_asymmetry = 0.03;
  /// The top face's known aspect, long / short edge (a cell knows the part it grasps; 1 for the cube);
  /// 0 = unknown, no check. A found quad whose pairs of opposite edges have a length ratio off this by a
  /// factor above max_aspect_deviation (either way) is refused (kNotAQuad): with a shadow across the top,
  /// the lit part alone is a narrower quad.
  double top_aspect = 0.0;
  double max_aspect_deviation = 1.5;
  /// Occluder test: every 2 px along each edge, the mean smoothed colour (occluder_probe_px − 2) …
  /// occluder_probe_px px beyond the silhouette (past a side face seen beyond the edge) looks like the
  /// gripper when its largest channel is ≤ occluder_max_value and its chromaticity within
  /// occluder_chroma_tolerance of occluder_rgb's; more than max_dark_samples such probes in a row on an
  /// edge → kOccluded (a finger is ≥ 10 mm wide; noise hits are isolated). The cube's shadow on the tray
  /// is dark too but bluish, so it does not count.
  Eigen::Vector3f occluder_rgb = Eigen::Vector3f(0.12f, 0.12f, 0.12f);
  double occluder_chroma_tolerance = 0.07;
  int occluder_max_value = 100;
  double occluder_probe_px = 4.0;
  int max_dark_samples = 2;
  /// false: sub-pixel edges from the binary top mask (midway between the inside and outside pixel), as
  /// kTopColour does; for comparison only (worse under blur and noise).
  bool grey_level_edges = true;
};

/// kModel's options (the silhouette test is ShadingOptions'; docs/perception.md, "Model method").
struct ModelOptions {
  /// The (undistorted) image's camera; its width and height must match the images.
  PinholeIntrinsics intrinsics;
  /// The cube's edge lengths: top face x, y and height [m] (a cell knows the part it grasps).
  Eigen::Vector3d cube_size_m = Eigen::Vector3d(0.05, 0.05, 0.03);
  /// Sub-pixel boundary: profiles ± profile_half_width_px across the fitted outline, none within
  /// vertex_exclusion_px of its vertices, no step below min_contrast grey levels (or 4 σ).
  double profile_half_width_px = 6.0;
  double vertex_exclusion_px = 4.0;
  double min_contrast = 15.0;
  /// A boundary point fits when |residual| ≤ max(min_outlier_px, outlier_sigma · σ) (σ = its noise plus
  /// model_error_px); the silhouette is the cube's alone when at most max_unsupported_fraction of all
  /// profiles, and of any outline edge's (≥ 12 profiles) at most max_edge_unsupported_fraction, lack a
  /// fitting point, and the inliers' normalised RMS is ≤ max_chi. Otherwise kOccluded / kNotAQuad.
  double min_outlier_px = 2.0;
  double outlier_sigma = 4.0;
  double model_error_px = 0.3;
  double max_unsupported_fraction = 0.08;
  double max_edge_unsupported_fraction = 0.2;
  double max_chi = 3.0;
};

struct CornerDetectorOptions {
  /// Which cue finds the top face; kTopColour is the library's default (its output is unchanged); scenarios
  /// default to kModel (runs/scenario/scenario.h, perception.method).
  CornerMethod method = CornerMethod::kTopColour;
  /// Options of kShading only (the shared ones below are used by both: min_area_px, border_margin_px,
  /// second_blob_fraction, min_hole_fraction, min_hole_px).
  ShadingOptions shading;
  /// Options of kModel only (it also uses shading's silhouette test and smoothing).
  ModelOptions model;

  // --- kTopColour (and shared) ---
  /// The top face's colour, linear RGB in [0, 1]. Only its chromaticity (r, g, b)/(r + g + b) is used, so
  /// shading that scales all channels alike does not matter. Must differ clearly from the cube's sides,
  /// the tray, the table and the background.
  Eigen::Vector3f face_rgb = Eigen::Vector3f(0.1f, 0.8f, 0.2f);
  /// A pixel belongs to the face when its chromaticity lies within this Euclidean distance of face_rgb's,
  /// or, with max_whitening > 0, of the segment from face_rgb's chromaticity towards grey, at most
  /// max_whitening of the way (a lit face: white ambient light and highlights add grey). 0: the point only
  /// (flat shading; the runner sets 0.6 for `scene.lighting: lit`). In [0, 1).
  double chroma_tolerance = 0.07;
  double max_whitening = 0.0;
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
  /// With occluder_grey_tolerance > 0 a dark pixel counts only when its chromaticity is within that of
  /// grey (the gripper is dark grey): a shadow on the tray or a dim side face keeps its colour (the runner
  /// sets 0.07 for `scene.lighting: lit`). 0: every dark pixel counts (flat shading has no shadows).
  int occluder_max_value = 60;
  double occluder_grey_tolerance = 0.0;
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
  /// The colour of what the cube rides on (the tray), linear RGB, or zero: unknown. Without a focus
  /// (CornerDetector::set_focus), a face-sized blob with this colour around it is preferred to one without
  /// (support_check.h): a box of the cube's colour on the table is not taken for the cube. All methods.
  Eigen::Vector3f support_rgb = Eigen::Vector3f::Zero();
};

}  // namespace vsgrasp::perception
