// Geometry of lit rendering without GL: validation of Scene::lighting, the bounding spheres and view-
// frustum test the renderer culls with, and the light's view for the shadow map (docs/render.md).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "sim/render/scene.h"

namespace vsgrasp::render {

/// Scene::light_dir finite and non-zero; Scene::lighting's fields in the ranges scene.h gives;
/// Primitive::specular finite and ≥ 0. Throws std::invalid_argument naming the field, its value and the
/// allowed range.
void check_lighting(const Scene& scene);

/// Radius of a sphere about the shape frame's origin that holds the whole primitive [m].
double bounding_radius(const Primitive& p);

/// Whether a sphere (centre c in the optical frame [m], radius r [m]) lies wholly outside one plane of
/// the view frustum: near/far, or an image border widened by 2 px. Conservative: true only when no point
/// of the sphere can reach a pixel.
bool outside_frustum(const Eigen::Vector3d& c, double r, const Intrinsics& k);

/// The light's view for one frame's shadow pass.
struct ShadowView {
  bool empty = true;  // no primitive to shadow (nothing in the camera's view): skip the pass
  /// World → light clip space, for the depth-only pass (GL conventions: depth −1..1, no y flip).
  Eigen::Matrix4d clip_T_world = Eigen::Matrix4d::Identity();
  /// World → (u, v, window depth, 1)·w: divided by w, the shadow map's texture coordinates and the
  /// depth a surface point would be stored with (w = 1 for a directional light).
  Eigen::Matrix4d texture_T_world = Eigen::Matrix4d::Identity();
  /// A bias of b metres along the light is b · bias_per_m / w² in window depth.
  double bias_per_m = 0;
  /// Edge of one texel [m]: over the fitted region (directional), at the scene centre (point).
  double texel_m = 0;
  /// Primitives the shadow pass draws (indices into Scene::primitives), nearest to the light first.
  std::vector<std::size_t> casters;
};

/// Fits the shadow map of `map_size`² texels to what `camera` can see.
/// Directional light (orthographic): the texture's square covers, in the light's image plane, the part
/// of each primitive's box (a cylinder's: the square prism around it) inside the camera's view frustum;
/// its edge is rounded up to a power of 2^(1/4) and its centre to whole texels, so that the texel grid
/// stays fixed in the world while the camera moves (no crawling shadow edges). Casters: every primitive
/// whose bounding sphere overlaps that square; depth range: theirs, padded.
/// Point light (perspective, square, symmetric): the axis from the light to the centre of the box
/// around all bounding spheres, the half-angle the widest sphere needs, at most 80° (beyond, surfaces
/// count as lit), near/far from the spheres.
ShadowView fit_shadow_view(const Scene& scene, const Camera& camera, int map_size);

}  // namespace vsgrasp::render
