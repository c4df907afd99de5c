// Corner accuracy against the ground-truth projection (docs/perception.md's table): random eye-in-hand views
// of the real scene as the servo sees them (hand top-down above the cube, slightly tilted), rendered in a
// scenario's look (scene.*), passed through its sensor model (camera.*) with a chosen blur, detected with its
// perception.method, and compared with sim::true_corner_pixels.
#pragma once

#include <cstdint>
#include <string>

#include "runs/scenario/scenario.h"
#include "sim/render/renderer.h"

namespace vsgrasp::bench {

struct AccuracyCase {
  std::string label;        // e.g. "lit, shading"
  runs::Scenario scenario;  // scene, perception and camera (incl. the sensor model) as an episode uses them
  double blur_px = 0;       // 0: no blur; else a linear blur of uniform length in [blur_px/2, 1.5 blur_px]
  int poses = 200;
  std::uint64_t seed = 1;
  std::string dump_dir;  // non-empty: the first 20 views as PNGs with true (+) and detected (o) corners
};

struct AccuracyRow {
  int poses = 0;           // views whose four true corners lie ≥ 5 px inside the image
  int unoccluded = 0;      // of which nothing is in front of the top face (depth test on a 5×5 grid)
  int found = 0;           // unoccluded views the detector accepted
  int found_occluded = 0;  // occluded views the detector accepted anyway
  /// Over the found unoccluded views' corners, to the nearest true corner (with blur: the true corner at
  /// mid-exposure, where the blurred image shows it).
  double rms_px = 0, max_px = 0;
  double occluded_max_px = 0;  // worst corner error of the accepted occluded views
  double ms_per_frame = 0;     // render + sensor + detection
  double image_changed = 0;    // fraction of bytes the sensor model changed (the noise is real)
  double found_share() const { return unoccluded ? static_cast<double>(found) / unoccluded : 0.0; }
};

/// Runs one case; throws runs::ScenarioError or std::invalid_argument for bad inputs.
AccuracyRow measure_corner_accuracy(render::Renderer& renderer, const AccuracyCase& c);

}  // namespace vsgrasp::bench
