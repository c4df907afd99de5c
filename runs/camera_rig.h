// The episode's cameras: the eye-in-hand camera on the hand (its pose from the simulated hand, its
// intrinsics from the scenario) and a fixed overview camera on the workspace; rendering, pixel noise and
// the perception pipeline (corner detection + identity tracking) for one camera frame.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>

#include "perception/corner_detector.h"
#include "perception/corner_measurement.h"
#include "perception/corner_tracker.h"
#include "runs/scenario.h"
#include "sim/render/renderer.h"
#include "sim/world.h"

namespace vsgrasp::runs {

/// Colours that keep the corner detector's assumptions (docs/perception.md): a green top face, nothing
/// else green, nothing but the fingers and the arm dark.
void apply_perception_colours(sim::WorldConfig& config);

/// One camera frame: the rendered eye-in-hand image, what perception found, and (for logs and tests
/// only) the true corner pixels.
struct CameraFrame {
  double time_s = 0;
  render::Camera camera;
  render::RenderResult image;                             // after pixel noise
  perception::CornerDetection detection;                  // tracked (stable corner indices)
  perception::CornerMeasurement measurement;              // what the controllers get
  std::array<std::optional<Eigen::Vector2d>, 4> true_px;  // ground truth, cube order
};

/// Wall time spent in the rig, summed over its frames [s].
struct CaptureTiming {
  double render_s = 0;      // render + readback + pixel noise
  double perception_s = 0;  // corner detection + identity tracking
  double truth_s = 0;       // ground-truth corner projection (logging only)
  int frames = 0;
};

class CameraRig {
 public:
  /// `renderer` is shared over the run's episodes; `seed` drives the pixel noise.
  CameraRig(render::Renderer& renderer, const CameraSpec& spec, std::uint64_t seed);

  /// Renders the eye-in-hand view of `world`, adds noise, detects and tracks the corners.
  const CameraFrame& capture(const sim::World& world);
  /// Renders the overview camera (for export only).
  render::RenderResult overview(const sim::World& world);

  const render::Intrinsics& intrinsics() const { return intrinsics_; }
  const CameraFrame& last() const { return frame_; }
  const CaptureTiming& timing() const { return timing_; }

 private:
  render::Renderer& renderer_;
  CameraSpec spec_;
  render::Intrinsics intrinsics_;
  perception::CornerDetector detector_;
  perception::CornerTracker tracker_;
  std::mt19937_64 noise_rng_;
  CameraFrame frame_;
  CaptureTiming timing_;
};

/// Mean distance between detected corners and the nearest true corners [px]; empty if not comparable.
std::optional<double> detection_error_px(const CameraFrame& frame);

}  // namespace vsgrasp::runs
