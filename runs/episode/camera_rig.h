// The episode's cameras: the eye-in-hand camera on the hand (its pose from the simulated hand, its
// intrinsics from the scenario) and a fixed overview camera on the workspace; rendering, pixel noise and
// the perception pipeline (corner detection + identity tracking) for one camera frame.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <random>

#include "control/arm_kinematics.h"
#include "perception/corner_detector.h"
#include "perception/corner_measurement.h"
#include "perception/corner_tracker.h"
#include "perception/image_undistorter.h"
#include "runs/scenario/episode_setup.h"
#include "runs/scenario/scenario.h"
#include "sim/render/renderer.h"
#include "sim/sensor/camera_sensor.h"
#include "sim/world.h"

namespace vsgrasp::runs {

/// The scene's colours (scene.cube_rgb, cube_top_rgb, tray_rgb, table_rgb) in the world's config.
void apply_scene_colours(const SceneSpec& scene, sim::WorldConfig& config);
/// The published look's colours (published_look()), which keep the top-colour detector's assumptions
/// (docs/perception.md): a green top face, nothing else green, nothing but the fingers and the arm dark.
void apply_perception_colours(sim::WorldConfig& config);

/// The renderer's lighting for a scenario's scene and an episode's light (flat: the fixed light).
render::Lighting scene_lighting(const SceneSpec& scene, const EpisodeLight& light);
/// scene.light_mount camera: puts the point light of `frame` at the camera (light_offset_m in its optical
/// frame); a directional light is left as it is.
void place_light(const SceneSpec& scene, const render::Camera& camera, render::Scene& frame);
/// The corner detector a scenario asks for (perception.method and the scene's colours).
perception::CornerDetectorOptions detector_options(const Scenario& scenario);

/// One camera frame: the rendered eye-in-hand image, what perception found, and (for logs and tests
/// only) the true corner pixels.
struct CameraFrame {
  double time_s = 0;
  render::Camera camera;
  render::RenderResult image;                             // after pixel noise and the sensor model
  perception::CornerDetection detection;                  // tracked (stable corner indices)
  perception::CornerMeasurement measurement;              // what the controllers get
  std::array<std::optional<Eigen::Vector2d>, 4> true_px;  // ground truth, cube order
};

/// Wall time spent in the rig, summed over its frames [s].
struct CaptureTiming {
  double render_s = 0;      // render + readback + pixel noise + sensor model
  double sensor_s = 0;      // of which the sensor model (camera.exposure_s ... read_noise_e)
  double perception_s = 0;  // lens undistortion + corner detection + identity tracking
  double truth_s = 0;       // ground-truth corner projection (logging only)
  int frames = 0;
};

class CameraRig {
 public:
  /// `renderer` is shared over the run's episodes (nullptr: no camera image; see capture()); `seed` drives
  /// the noise; `light` is the episode's. `arm` gives the camera's attitude from the joint readings
  /// (perception.method model); it must outlive the rig.
  CameraRig(render::Renderer* renderer, const Scenario& scenario, const EpisodeLight& light,
            std::uint64_t seed, const control::ArmKinematics& arm);

  /// Renders the eye-in-hand view of `world`, applies noise and the sensor model, undistorts (with the
  /// calibrated lens) for perception, detects and tracks the corners. Without a renderer only the camera
  /// pose and the true corners are filled: no image, and a detection that is not complete (reason
  /// "not_rendered"): the privileged state observation of the stepping API.
  const CameraFrame& capture(const sim::World& world);
  bool renders() const { return renderer_ != nullptr; }
  /// Renders the overview camera (for export only).
  render::RenderResult overview(const sim::World& world);

  const render::Intrinsics& intrinsics() const { return intrinsics_; }
  const CameraFrame& last() const { return frame_; }
  const CaptureTiming& timing() const { return timing_; }

 private:
  /// The image motion of the cube's top centre during the exposure (the blur's one global shift).
  Eigen::Vector2d exposure_shift(const sim::World& world, const render::Camera& camera);

  render::Renderer* renderer_;
  const control::ArmKinematics& arm_;
  CameraSpec spec_;
  SceneSpec scene_spec_;
  render::Intrinsics intrinsics_;
  render::Lighting lighting_;
  Eigen::Vector3d light_dir_;
  perception::CornerDetector detector_;
  perception::CornerTracker tracker_;
  std::mt19937_64 noise_rng_;
  sensor::CameraSensor sensor_;
  std::optional<perception::ImageUndistorter> undistort_;  // the calibrated lens, inverted for perception
  cv::Mat undistorted_;
  std::optional<Eigen::Isometry3d> previous_camera_;
  Eigen::Vector3d previous_top_ = Eigen::Vector3d::Zero();
  CameraFrame frame_;
  CaptureTiming timing_;
};

/// Mean distance between detected corners and the nearest true corners [px]; empty if not comparable.
std::optional<double> detection_error_px(const CameraFrame& frame);

}  // namespace vsgrasp::runs
