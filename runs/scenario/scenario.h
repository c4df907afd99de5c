// A scenario: everything a user varies between runs, loaded from YAML (assets/scenarios/*.yaml).
// Every key is optional; absent keys take the documented defaults below. Unknown keys, wrong types,
// out-of-range values and NaN are errors (ScenarioError, exit code 2).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/enum_names.h"
#include "common/reach_band.h"
#include "control/grasp_settings.h"
#include "runs/scenario/yaml_reader.h"
#include "sim/render/scene.h"
#include "sim/sensor/sensor_spec.h"

namespace vsgrasp::runs {

enum class MotionType { kLine, kAccel, kCircle };
inline constexpr EnumNames<MotionType, 3> kMotionTypeNames{
    "motion type",
    {{{MotionType::kLine, "line"}, {MotionType::kAccel, "accel"}, {MotionType::kCircle, "circle"}}}};

struct CubeSpec {
  std::vector<double> size_m{0.05, 0.05, 0.03};  // x, y, z edge lengths (paper: 50x50x30 mm)
  double mass_kg = 0.1;
  double friction = 1.0;
  Interval yaw_deg{-45.0, 45.0};  // initial yaw about z, drawn per episode
};

struct MotionSpec {
  MotionType type = MotionType::kLine;
  Interval speed_mps{0.010, 0.010};    // line/accel: initial speed; circle: speed along the circle
  Interval direction_deg{0.0, 360.0};  // line/accel: heading in the world XY plane, drawn per episode
  double accel_mps2 = 0.0;             // accel: along the heading (negative decelerates)
  double circle_radius_m = 0.05;       // circle: radius; the circle passes through the start point
};

/// Where the cube may start and where it must stay: polar coordinates about the J1 axis.
struct WorkspaceSpec {
  Interval start_radius_m{0.44, 0.50};
  Interval start_azimuth_deg{-35.0, 35.0};
  Interval reach_radius_m{0.41, 0.53};  // the cube's path must stay in this band for path_check_s
  double reach_azimuth_deg = 60.0;      // |azimuth| limit of that band
  double path_check_s = 8.0;
  /// What keeps the cube in reach: "redraw" (start and heading are redrawn until the straight path stays
  /// in the band for path_check_s: fast motions keep only near-tangential headings) or "shuttle" (motion
  /// type line only: the tray reverses where the line through the start leaves the band, like a shuttle
  /// table, so every drawn heading runs).
  std::string boundary = "redraw";
};

struct CameraSpec {
  int width = 640;
  int height = 480;
  double fov_y_deg = 60.0;
  double rate_hz = 50.0;         // paper: Ts = 0.02 s
  double pixel_noise_std = 0.0;  // Gaussian noise added to each channel, grey levels (the simple model)
  /// The sensor model (sim/sensor, docs/sensor.md): blur over exposure_s, lens distortion
  /// [k1, k2, p1, p2, k3] (OpenCV's model; perception undistorts with the same, calibrated, values),
  /// shot noise, read noise [e-] with gain [e- per grey level], 8-bit quantisation.
  double exposure_s = 0.0;
  std::vector<double> distortion{0.0, 0.0, 0.0, 0.0, 0.0};
  bool shot_noise = false;
  double gain_e_per_dn = 20.0;
  double read_noise_e = 0.0;
};

/// How the scene looks (docs/scenarios.md). lit (the default): per-pixel Lambert + Blinn-Phong with
/// shadows from one directional light whose elevation, azimuth and intensity are drawn per episode from
/// these intervals; flat: one colour per face, lit per vertex by a fixed light (the published figures:
/// published_look()).
/// How far towards grey a lit top face's chromaticity may be whitened (white ambient light, highlights) and
/// still be the top colour: the top-colour detector's max_whitening in a lit scene, and the colour checks'.
constexpr double kLitTopColourWhitening = 0.6;

struct SceneSpec {
  std::string lighting = "lit";
  /// lit: "world": a directional light fixed in the cell (elevation, azimuth below); "camera": a point
  /// light on the camera (a ring light around the lens, light_offset_m in the optical frame), which moves
  /// with the hand: its shadows fall behind what the camera sees.
  std::string light_mount = "world";
  std::vector<double> light_offset_m{0.0, 0.0, 0.0};
  Interval light_elevation_deg{55.0, 85.0};  // above the horizontal
  Interval light_azimuth_deg{0.0, 360.0};    // from world +x towards +y, where the light comes from
  Interval light_intensity{0.9, 1.1};        // scale of the diffuse and specular terms
  double ambient = 0.35;
  double diffuse = 0.65;
  double specular = 0.1;
  double shininess = 32.0;
  bool shadows = true;
  int shadow_map_size = 1024;  // texels per side of the shadow map (cost on llvmpipe: docs/render.md)
  std::vector<double> cube_rgb{0.8, 0.15, 0.1};
  /// The +z face's own colour (the published figures' green: published_look()), or empty (`same` in
  /// YAML, the default): one colour cube.
  std::vector<double> cube_top_rgb{};
  std::vector<double> tray_rgb{0.35, 0.4, 0.6};
  std::vector<double> table_rgb{0.6, 0.55, 0.5};
};

/// The band the cube's centre stays in (workspace.reach_*), for the draws and for the grasp stage.
ReachBand reach_band(const WorkspaceSpec& workspace);

/// The published figures' look: flat shading and the green top face (with perception.method top_colour),
/// other keys as SceneSpec's defaults. The shipped scenarios but realistic.yaml state it.
SceneSpec published_look();

/// What the corner detector segments (docs/perception.md): model (the default): the cube fitted to its
/// silhouette (one-colour cube); top_colour: the top face's own colour (needs scene.cube_top_rgb);
/// shading: the cube's colour for its silhouette and the lit top face's brightness.
struct PerceptionSpec {
  std::string method = "model";
};

/// The speed both controllers lift the cube at [m/s] (not a key; the grasp stage's lift_speed_mps and
/// the oracle's lift).
inline constexpr double kGraspLiftSpeedMps = 0.05;

/// grasp.*: the grasp's motion (approach height, descent speed, lift, hold, close time;
/// control/grasp_settings.h) and the jaws' squeeze.
struct GraspSpec : control::GraspMotion {
  double close_force_n = 15.0;
};

/// clutter.*: boxes other than the cube on the table, in view of the cameras and in the physics
/// (docs/sim.md, "Clutter"; docs/perception.md, "Distractors"). Each box is drawn per episode from a
/// random stream of its own (runs/scenario/episode_setup.h), so boxes: 0 leaves every episode as it was.
struct ClutterSpec {
  int boxes = 0;
  /// "other": the colour `rgb`, which must differ from the cube's colours; "cube": the cube's colours
  /// (scene.cube_rgb, the top scene.cube_top_rgb), the detectors' hard case.
  std::string colour = "other";
  std::vector<double> rgb{0.85, 0.75, 0.1};  // a yellow apart from the cube's, the tray's and the table's
  /// "static": each box rests on the table (a dynamic body the hand can push); "line": each box slides
  /// along a straight line of its own at speed_mps (kinematic, like the tray).
  std::string motion = "static";
  Interval speed_mps{0.01, 0.01};
  std::vector<double> size_m{0.05, 0.05, 0.03};
  /// Centre distance from the cube's start [m]; draws whose box would touch the tray (or another box) in
  /// the first workspace.path_check_s are redrawn.
  Interval distance_m{0.18, 0.24};
  double mass_kg = 0.1;
};

struct JudgeSpec {
  double min_finger_force_n = 0.2;  // a finger touches the cube with at least this normal force
  double opposing_dot = -0.9;       // n_L . n_R below this
  double lift_tolerance_m = 0.005;  // cube must rise by lift_m within this
  double max_slip_m = 0.005;        // cube vs TCP motion during the hold
};

/// The FIRL-DRNN learner's settings (`controller.firl:`, docs/firl.md). Keys a weights file fixes (rule,
/// n_units) must match the file's.
struct FirlSpec {
  std::string rule = "srv";  // paper (eq. 7-13 verbatim) | srv (Gullapalli's stochastic real-valued rule)
  int n_units = 30;          // N (paper: 30); 5 outputs are fixed by the task
  std::string inputs = "errors";  // errors: the paper's 8 | errors_and_velocity: 16 (a variant, docs/firl.md)
  double input_scale_px = 2.0;    // net input = (s - s*) / this, per corner coordinate
  double velocity_scale_pxps = 40.0;    // errors_and_velocity: input = (ds/dt - ds*/dt) / this
  double output_speed_fraction = 0.25;  // output 1 = this fraction of each joint's Table 1 speed
  double learning_rate = 1e-3;          // eta of eq. (13) / the SRV update
  std::string sigma_schedule = "eq8";   // eq8: sigma of eq. (8), clipped to [sigma_min, sigma_max] | constant
  double sigma = 0.1;                   // sigma_schedule constant: the noise sigma
  double sigma_min = 0.01;              // eq. (8) sigma clipped to [sigma_min, sigma_max] (output units)
  double sigma_max = 0.1;
  double baseline_rate = 0.05;       // srv: rate of the reinforcement baseline
  double max_update_norm = -1.0;     // clip of |dW|; -1: the rule's default (srv 0.01, paper none)
  double max_abs_weight = 100.0;     // |w| above this: learner_diverged
  double init_weight_std = 0.1;      // W ~ N(0, s^2), output rows 0 (`vsgrasp train` without --init)
  double fallback_err_px = 60.0;     // eq. (14) above this while the net servoes: re-approach (coarse)
  double reinforcement_scale = 1.0;  // r = clamp(this * critic(e, de), -1, 1)
  int credit_delay_steps =
      -1;  // r(t) credits the action this many steps before; -1: the rule's (srv 1, paper 5)
};

/// The closed-loop controllers' settings (`controller:`; IBVS and its grasp stage). The oracle ignores them.
/// The grasp stage's thresholds (align_err_px, align_frames, coarse_to_track_px, visual_min_height_m,
/// target_lost_s, search_timeout_s, lead_s; control/grasp_settings.h), then the rest.
struct ControllerSpec : control::StageThresholds {
  std::string variant = "feedforward";  // plain | kalman | feedforward (IBVS law, docs/closed_loop.md)
  double gain_per_s = 5.0;              // lambda
  std::string depth_mode = "plane";     // plane | apparent_size | reference
  double speed_fraction = 1.0;          // saturation at this fraction of Table 1
  // Kalman filter (perception::KalmanConfig)
  double kalman_process_std_pxps2 = 2.0;
  double kalman_measurement_std_px = 0.5;
  int kalman_max_missed_frames = 10;
  FirlSpec firl;  // --controller firl
};

struct Scenario {
  std::string name = "default";
  std::string file;  // where it was loaded from ("" = built-in defaults)
  /// What messages name: the file (or "built-in scenario") and its --set overrides.
  std::string source() const { return label.empty() ? (file.empty() ? "built-in scenario" : file) : label; }
  std::string label;  // set by load_scenario: "FILE with --set K=V, --set ..." ("" = as `file`)
  /// Every key with the value used (file, --set or default), as load_scenario read them: the resolved
  /// scenario of manifests, hashes and `vsgrasp config` (runs/scenario/scenario_yaml.h). Empty for
  /// Scenario{}.
  ResolvedTree resolved;
  double episode_timeout_s = 40.0;
  CubeSpec cube;
  MotionSpec motion;
  WorkspaceSpec workspace;
  CameraSpec camera;
  SceneSpec scene;
  PerceptionSpec perception;
  GraspSpec grasp;
  JudgeSpec judge;
  ControllerSpec controller;
  ClutterSpec clutter;
};

/// The physics rate of every episode (sim::PhysicsConfig default, docs/design.md §5).
inline constexpr double kPhysicsRateHz = 240.0;

/// Physics steps per camera frame: the camera period rounded to whole steps (50 Hz -> 5 steps, 48 Hz).
inline int camera_steps_per_frame(const CameraSpec& camera) {
  return std::max(1, static_cast<int>(std::lround(kPhysicsRateHz / camera.rate_hz)));
}
/// The camera period the controllers and the predictor are given [s].
inline double camera_frame_period_s(const CameraSpec& camera) {
  return camera_steps_per_frame(camera) / kPhysicsRateHz;
}

/// The defaults (the paper's set-up: 10 mm/s straight line in XY, random start and heading).
Scenario default_scenario();

/// `--set KEY=VALUE`: a dotted scenario key (motion.speed_mps) and a YAML value, applied over the file.
struct ScenarioOverride {
  std::string key;
  std::string value;
};

/// Loads and validates a scenario file ("" = the built-in defaults), with `overrides` applied on top.
/// Throws ScenarioError naming the file (or the --set), key and allowed range.
Scenario load_scenario(const std::string& path, const std::vector<ScenarioOverride>& overrides = {});

/// Checks cross-field constraints (e.g. the reach band contains the start band). Throws ScenarioError.
void validate(const Scenario& scenario);

std::string to_string(MotionType type);

/// The eye-in-hand camera's pinhole intrinsics (square pixels, centred principal point).
render::Intrinsics camera_intrinsics(const CameraSpec& camera);
/// camera.distortion as the sensor's lens, and the whole sensor model of camera.* (sim/sensor).
sensor::LensDistortion lens_distortion(const CameraSpec& camera);
sensor::SensorSpec sensor_spec(const CameraSpec& camera);

}  // namespace vsgrasp::runs
