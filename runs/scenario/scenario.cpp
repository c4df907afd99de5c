#include "runs/scenario/scenario.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "perception/whitened_chromaticity.h"
#include "runs/scenario/scenario_overrides.h"
#include "runs/scenario/scenario_section.h"
#include "sim/sensor/lens_distortion.h"

namespace vsgrasp::runs {
namespace {

void read_cube(ScenarioSection m, CubeSpec& c) {
  c.size_m = m.numbers("size_m", c.size_m);
  c.mass_kg = m.number("mass_kg", c.mass_kg);
  c.friction = m.number("friction", c.friction);
  c.yaw_deg = m.interval("yaw_deg", c.yaw_deg);
  m.finish();
}

void read_motion(ScenarioSection m, MotionSpec& s) {
  s.type = from_name(kMotionTypeNames, m.choice("type", to_string(s.type)));
  s.speed_mps = m.interval("speed_mps", s.speed_mps);
  s.direction_deg = m.interval("direction_deg", s.direction_deg);
  s.accel_mps2 = m.number("accel_mps2", s.accel_mps2);
  s.circle_radius_m = m.number("circle_radius_m", s.circle_radius_m);
  m.finish();
}

void read_workspace(ScenarioSection m, WorkspaceSpec& w) {
  w.start_radius_m = m.interval("start_radius_m", w.start_radius_m);
  w.start_azimuth_deg = m.interval("start_azimuth_deg", w.start_azimuth_deg);
  w.reach_radius_m = m.interval("reach_radius_m", w.reach_radius_m);
  w.reach_azimuth_deg = m.number("reach_azimuth_deg", w.reach_azimuth_deg);
  w.path_check_s = m.number("path_check_s", w.path_check_s);
  w.boundary = m.choice("boundary", w.boundary);
  m.finish();
}

void read_camera(ScenarioSection m, CameraSpec& c) {
  c.width = m.integer("width", c.width);
  c.height = m.integer("height", c.height);
  c.fov_y_deg = m.number("fov_y_deg", c.fov_y_deg);
  c.rate_hz = m.number("rate_hz", c.rate_hz);
  c.pixel_noise_std = m.number("pixel_noise_std", c.pixel_noise_std);
  c.exposure_s = m.number("exposure_s", c.exposure_s);
  c.distortion = m.numbers("distortion", c.distortion);
  c.shot_noise = m.boolean("shot_noise", c.shot_noise);
  c.gain_e_per_dn = m.number("gain_e_per_dn", c.gain_e_per_dn);
  c.read_noise_e = m.number("read_noise_e", c.read_noise_e);
  m.finish();
}

void read_scene(ScenarioSection m, SceneSpec& s) {
  s.lighting = m.choice("lighting", s.lighting);
  s.light_mount = m.choice("light_mount", s.light_mount);
  s.light_offset_m = m.numbers("light_offset_m", s.light_offset_m);
  s.light_elevation_deg = m.interval("light_elevation_deg", s.light_elevation_deg);
  s.light_azimuth_deg = m.interval("light_azimuth_deg", s.light_azimuth_deg);
  s.light_intensity = m.interval("light_intensity", s.light_intensity);
  s.ambient = m.number("ambient", s.ambient);
  s.diffuse = m.number("diffuse", s.diffuse);
  s.specular = m.number("specular", s.specular);
  s.shininess = m.number("shininess", s.shininess);
  s.shadows = m.boolean("shadows", s.shadows);
  s.shadow_map_size = m.integer("shadow_map_size", s.shadow_map_size);
  s.cube_rgb = m.numbers("cube_rgb", s.cube_rgb);
  s.cube_top_rgb = m.numbers_or_word("cube_top_rgb", s.cube_top_rgb);
  s.tray_rgb = m.numbers("tray_rgb", s.tray_rgb);
  s.table_rgb = m.numbers("table_rgb", s.table_rgb);
  m.finish();
}

void read_perception(ScenarioSection m, PerceptionSpec& p) {
  p.method = m.choice("method", p.method);
  m.finish();
}

void read_grasp(ScenarioSection m, GraspSpec& g) {
  g.approach_height_m = m.number("approach_height_m", g.approach_height_m);
  g.descend_speed_mps = m.number("descend_speed_mps", g.descend_speed_mps);
  g.lift_m = m.number("lift_m", g.lift_m);
  g.hold_s = m.number("hold_s", g.hold_s);  // the judge must watch a hold
  g.close_force_n = m.number("close_force_n", g.close_force_n);
  g.close_time_s = m.number("close_time_s", g.close_time_s);
  m.finish();
}

void read_judge(ScenarioSection m, JudgeSpec& j) {
  j.min_finger_force_n = m.number("min_finger_force_n", j.min_finger_force_n);
  // the judge asks n_L.n_R < opposing_dot, which no contact meets at -1
  j.opposing_dot = m.number("opposing_dot", j.opposing_dot);
  j.lift_tolerance_m = m.number("lift_tolerance_m", j.lift_tolerance_m);
  j.max_slip_m = m.number("max_slip_m", j.max_slip_m);
  m.finish();
}

void read_controller(ScenarioSection m, ControllerSpec& c) {
  c.variant = m.choice("variant", c.variant);
  c.gain_per_s = m.number("gain_per_s", c.gain_per_s);
  c.depth_mode = m.choice("depth_mode", c.depth_mode);
  c.speed_fraction = m.number("speed_fraction", c.speed_fraction);
  c.align_err_px = m.number("align_err_px", c.align_err_px);
  c.align_frames = m.integer("align_frames", c.align_frames);
  c.coarse_to_track_px = m.number("coarse_to_track_px", c.coarse_to_track_px);
  c.servo_from_first_view = m.boolean("servo_from_first_view", c.servo_from_first_view);
  c.visual_min_height_m = m.number("visual_min_height_m", c.visual_min_height_m);
  c.target_lost_s = m.number("target_lost_s", c.target_lost_s);
  c.search_timeout_s = m.number("search_timeout_s", c.search_timeout_s);
  c.lead_s = m.number("lead_s", c.lead_s);
  c.intercept = m.boolean("intercept", c.intercept);
  c.intercept_min_speed_mps = m.number("intercept_min_speed_mps", c.intercept_min_speed_mps);
  c.intercept_descend_speed_mps = m.number("intercept_descend_speed_mps", c.intercept_descend_speed_mps);
  c.intercept_max_sigma_m = m.number("intercept_max_sigma_m", c.intercept_max_sigma_m);
  ScenarioSection k = m.section("kalman");
  c.kalman_process_std_pxps2 = k.number("process_std_pxps2", c.kalman_process_std_pxps2);
  c.kalman_measurement_std_px = k.number("measurement_std_px", c.kalman_measurement_std_px);
  c.kalman_max_missed_frames = k.integer("max_missed_frames", c.kalman_max_missed_frames);
  k.finish();
  ScenarioSection f = m.section("firl");
  FirlSpec& l = c.firl;
  l.rule = f.choice("rule", l.rule);
  l.n_units = f.integer("n_units", l.n_units);
  l.inputs = f.choice("inputs", l.inputs);
  l.input_scale_px = f.number("input_scale_px", l.input_scale_px);
  l.velocity_scale_pxps = f.number("velocity_scale_pxps", l.velocity_scale_pxps);
  l.output_speed_fraction = f.number("output_speed_fraction", l.output_speed_fraction);
  l.learning_rate = f.number("learning_rate", l.learning_rate);
  l.sigma_schedule = f.choice("sigma_schedule", l.sigma_schedule);
  l.sigma = f.number("sigma", l.sigma);
  l.sigma_min = f.number("sigma_min", l.sigma_min);
  l.sigma_max = f.number("sigma_max", l.sigma_max);
  l.baseline_rate = f.number("baseline_rate", l.baseline_rate);
  if (f.has("max_update_norm")) l.max_update_norm = f.number("max_update_norm", l.max_update_norm);
  l.max_abs_weight = f.number("max_abs_weight", l.max_abs_weight);
  l.init_weight_std = f.number("init_weight_std", l.init_weight_std);
  l.fallback_err_px = f.number("fallback_err_px", l.fallback_err_px);
  l.reinforcement_scale = f.number("reinforcement_scale", l.reinforcement_scale);
  if (f.has("credit_delay_steps"))
    l.credit_delay_steps = f.integer("credit_delay_steps", l.credit_delay_steps);
  f.finish();
  m.finish();
}

void read_clutter(ScenarioSection m, ClutterSpec& c) {
  c.boxes = m.integer("boxes", c.boxes);
  c.colour = m.choice("colour", c.colour);
  c.rgb = m.numbers("rgb", c.rgb);
  c.motion = m.choice("motion", c.motion);
  c.speed_mps = m.interval("speed_mps", c.speed_mps);
  c.size_m = m.numbers("size_m", c.size_m);
  c.distance_m = m.interval("distance_m", c.distance_m);
  c.mass_kg = m.number("mass_kg", c.mass_kg);
  m.finish();
}

// Chromaticity (r, g, b) / (r + g + b): what the colour segmentation compares (shading-invariant).
Eigen::Vector3d chromaticity(const std::vector<double>& rgb) {
  const Eigen::Vector3d c(rgb[0], rgb[1], rgb[2]);
  return c.sum() > 0 ? Eigen::Vector3d(c / c.sum()) : Eigen::Vector3d(1.0 / 3, 1.0 / 3, 1.0 / 3);
}

std::string rgb_text(const std::vector<double>& rgb) {
  std::ostringstream t;
  t << "[" << rgb[0] << ", " << rgb[1] << ", " << rgb[2] << "]";
  return t.str();
}

/// The segmented colour must differ in chromaticity from its neighbours by twice the detector's
/// tolerance (perception::CornerDetectorOptions::chroma_tolerance = 0.07).
/// With whitening > 0 (a lit top colour) the distance is to the segment from rgb's chromaticity towards grey,
/// up to that fraction of the way (what the top-colour detector accepts in a lit scene).
void check_colour_apart(const std::string& where, const std::string& key, const std::vector<double>& rgb,
                        const std::string& other_key, const std::vector<double>& other,
                        double whitening = 0) {
  constexpr double kMinChromaDistance = 0.14;
  const double d = perception::distance_to_whitened(chromaticity(other), chromaticity(rgb), whitening);
  if (d < kMinChromaDistance) {
    std::ostringstream msg;
    msg << where << ": key '" << key << "' " << rgb_text(rgb) << " is too close in colour to '" << other_key
        << "' " << rgb_text(other) << " for the corner detector (chromaticity distance " << d
        << ", needs >= " << kMinChromaDistance << "): choose more distinct colours";
    throw ScenarioError(msg.str());
  }
}

void validate_camera_and_scene(const Scenario& s, const std::string& where) {
  const CameraSpec& c = s.camera;
  if (c.exposure_s > camera_frame_period_s(c) + 1e-12) {
    std::ostringstream msg;
    msg << where << ": key 'camera.exposure_s' (" << c.exposure_s << ") must not exceed the camera period ("
        << camera_frame_period_s(c) << " s at camera.rate_hz " << c.rate_hz << ")";
    throw ScenarioError(msg.str());
  }
  const sensor::LensDistortion lens = lens_distortion(c);
  if (const auto why = sensor::distortion_folds(camera_intrinsics(c), lens)) {
    throw ScenarioError(where + ": key 'camera.distortion' does not describe a usable lens: " + *why +
                        " (allowed: coefficients in [-1, 1] whose map stays one-to-one over the image; the "
                        "wider camera.fov_y_deg, the further the image reaches into the lens's edge: at the "
                        "default 60 deg and 640x480, k1 alone must be at least about -0.23)");
  }
  const SceneSpec& sc = s.scene;
  if (s.perception.method == "top_colour") {
    if (sc.cube_top_rgb.empty())
      throw ScenarioError(where +
                          ": key 'perception.method' is 'top_colour', but 'scene.cube_top_rgb' is 'same' "
                          "(a one-colour cube has no top colour to segment): use perception.method: "
                          "shading, or give the top face its own colour");
    const double w = sc.lighting == "lit" ? kLitTopColourWhitening : 0.0;
    check_colour_apart(where, "scene.cube_top_rgb", sc.cube_top_rgb, "scene.cube_rgb", sc.cube_rgb, w);
    check_colour_apart(where, "scene.cube_top_rgb", sc.cube_top_rgb, "scene.tray_rgb", sc.tray_rgb, w);
    check_colour_apart(where, "scene.cube_top_rgb", sc.cube_top_rgb, "scene.table_rgb", sc.table_rgb, w);
  } else {
    if (s.perception.method == "shading" && !sc.cube_top_rgb.empty())
      throw ScenarioError(
          where +
          ": key 'perception.method' is 'shading', which finds the cube as the pixels of "
          "scene.cube_rgb and its top as their brightest face, but 'scene.cube_top_rgb' "
          "gives the top another colour, so the top is never found (closed loop, paper.yaml's "
          "motion: no episode grasped in the flat or lit looks): set scene.cube_top_rgb: "
          "same, or use perception.method: top_colour");
    if (s.perception.method == "model" && !sc.cube_top_rgb.empty())
      throw ScenarioError(where +
                          ": key 'perception.method' is 'model', which fits the cube to its one-colour "
                          "silhouette, but 'scene.cube_top_rgb' gives the top a colour of its own: set "
                          "scene.cube_top_rgb: same");
    check_colour_apart(where, "scene.cube_rgb", sc.cube_rgb, "scene.tray_rgb", sc.tray_rgb);
    check_colour_apart(where, "scene.cube_rgb", sc.cube_rgb, "scene.table_rgb", sc.table_rgb);
  }
  // clutter.colour other: a colour no detector takes for the cube's
  if (s.clutter.boxes > 0 && s.clutter.colour == "other") {
    check_colour_apart(where, "clutter.rgb", s.clutter.rgb, "scene.cube_rgb", sc.cube_rgb,
                       sc.lighting == "lit" ? kLitTopColourWhitening : 0.0);
    if (!sc.cube_top_rgb.empty())
      check_colour_apart(where, "clutter.rgb", s.clutter.rgb, "scene.cube_top_rgb", sc.cube_top_rgb,
                         sc.lighting == "lit" ? kLitTopColourWhitening : 0.0);
  }
}

}  // namespace

render::Intrinsics camera_intrinsics(const CameraSpec& camera) {
  return render::Intrinsics::from_vertical_fov(camera.width, camera.height,
                                               camera.fov_y_deg * std::numbers::pi / 180.0);
}

sensor::LensDistortion lens_distortion(const CameraSpec& camera) {
  const auto& d = camera.distortion;
  sensor::LensDistortion lens;
  lens.k1 = d[0];
  lens.k2 = d[1];
  lens.p1 = d[2];
  lens.p2 = d[3];
  lens.k3 = d[4];
  return lens;
}

sensor::SensorSpec sensor_spec(const CameraSpec& camera) {
  sensor::SensorSpec spec;
  spec.exposure_s = camera.exposure_s;
  spec.distortion = lens_distortion(camera);
  spec.shot_noise = camera.shot_noise;
  spec.gain_e_per_dn = camera.gain_e_per_dn;
  spec.read_noise_e = camera.read_noise_e;
  return spec;
}

std::string to_string(MotionType type) { return to_name(kMotionTypeNames, type); }

Scenario default_scenario() { return Scenario{}; }

ReachBand reach_band(const WorkspaceSpec& w) {
  return ReachBand{w.reach_radius_m.min, w.reach_radius_m.max, w.reach_azimuth_deg};
}

SceneSpec published_look() {
  SceneSpec s;
  s.lighting = "flat";
  s.cube_top_rgb = {0.1, 0.8, 0.2};
  return s;
}

namespace {
Scenario read_scenario(const YAML::Node& tree, const std::string& path, const std::string& label);
}

Scenario load_scenario(const std::string& path, const std::vector<ScenarioOverride>& overrides) {
  YAML::Node tree = path.empty() ? YAML::Node(YAML::NodeType::Map) : YamlMap::parse_file(path);
  std::string label = path.empty() ? "built-in scenario" : path;
  for (const auto& o : overrides) {
    apply_override(tree, o);  // a key below a value fails here, naming it
    label += (&o == &overrides.front() ? " with --set " : ", --set ") + o.key + "=" + o.value;
  }
  // a key set twice, or set beside its whole section (--set 'motion={...}' and motion.speed_mps): the later
  // one would silently win
  const auto overlap = [](const std::string& a, const std::string& b) {
    return a == b || a.rfind(b + ".", 0) == 0 || b.rfind(a + ".", 0) == 0;
  };
  for (std::size_t i = 0; i < overrides.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (overlap(overrides[k].key, overrides[i].key))
        throw ScenarioError("--set " + overrides[i].key + "=" + overrides[i].value + " and --set " +
                            overrides[k].key + "=" + overrides[k].value +
                            " set the same key twice (--speed-mps sets motion.speed_mps too): give it once");
  try {  // yaml-cpp's own conversions are the file's errors too: named, never escaping as YAML::Exception
    return read_scenario(tree, path, label);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(label + ":" + std::to_string(e.mark.line + 1) +
                        ": cannot read the scenario: " + e.msg);
  }
}

namespace {
Scenario read_scenario(const YAML::Node& tree, const std::string& path, const std::string& label) {
  ScenarioSection root(YamlMap::from_root(tree, label));
  Scenario s = default_scenario();
  s.file = path;
  s.label = label;
  s.name = root.folder_name("name", s.name);
  s.episode_timeout_s = root.number("episode_timeout_s", s.episode_timeout_s);
  read_cube(root.section("cube"), s.cube);
  read_motion(root.section("motion"), s.motion);
  read_workspace(root.section("workspace"), s.workspace);
  read_camera(root.section("camera"), s.camera);
  read_scene(root.section("scene"), s.scene);
  read_perception(root.section("perception"), s.perception);
  read_grasp(root.section("grasp"), s.grasp);
  read_judge(root.section("judge"), s.judge);
  read_controller(root.section("controller"), s.controller);
  read_clutter(root.section("clutter"), s.clutter);
  root.finish();
  s.resolved = root.resolved();
  validate(s);
  return s;
}
}  // namespace

void validate(const Scenario& s) {
  const std::string where = s.source();
  if (s.controller.visual_min_height_m >= s.grasp.approach_height_m) {
    throw ScenarioError(where + ": key 'controller.visual_min_height_m' (" +
                        std::to_string(s.controller.visual_min_height_m) +
                        ") must be below 'grasp.approach_height_m' (" +
                        std::to_string(s.grasp.approach_height_m) + ")");
  }
  if (s.judge.min_finger_force_n >= s.grasp.close_force_n) {
    throw ScenarioError(where + ": key 'judge.min_finger_force_n' (" +
                        std::to_string(s.judge.min_finger_force_n) +
                        " N) must be below 'grasp.close_force_n' (" + std::to_string(s.grasp.close_force_n) +
                        " N): the jaws never press harder than that, so no finger would count as touching");
  }
  if (s.controller.firl.sigma_schedule == "constant" && s.controller.firl.rule == "paper") {
    throw ScenarioError(where +
                        ": key 'controller.firl.sigma_schedule' is 'constant', but the paper rule's "
                        "sigma is eq. (8) by definition (use sigma_schedule: eq8, or rule: srv)");
  }
  if (s.controller.firl.sigma_min > s.controller.firl.sigma_max) {
    throw ScenarioError(where + ": key 'controller.firl.sigma_min' (" +
                        std::to_string(s.controller.firl.sigma_min) +
                        ") must not exceed 'controller.firl.sigma_max' (" +
                        std::to_string(s.controller.firl.sigma_max) + ")");
  }
  validate_camera_and_scene(s, where);
  const auto& w = s.workspace;
  if (w.boundary == "shuttle" && s.motion.type != MotionType::kLine) {
    throw ScenarioError(
        where + ": key 'workspace.boundary' is 'shuttle', which applies to 'motion.type: line' only (got '" +
        to_string(s.motion.type) + "'; use boundary: redraw)");
  }
  if (w.start_radius_m.min < w.reach_radius_m.min || w.start_radius_m.max > w.reach_radius_m.max) {
    std::ostringstream msg;
    msg << where << ": key 'workspace.start_radius_m' {min: " << w.start_radius_m.min
        << ", max: " << w.start_radius_m.max
        << "} must lie inside 'workspace.reach_radius_m' {min: " << w.reach_radius_m.min
        << ", max: " << w.reach_radius_m.max << "}: narrow the one or widen the other";
    throw ScenarioError(msg.str());
  }
  if (std::abs(w.start_azimuth_deg.min) > w.reach_azimuth_deg ||
      std::abs(w.start_azimuth_deg.max) > w.reach_azimuth_deg) {
    std::ostringstream msg;
    msg << where << ": key 'workspace.start_azimuth_deg' {min: " << w.start_azimuth_deg.min
        << ", max: " << w.start_azimuth_deg.max << "} must lie within +-'workspace.reach_azimuth_deg' ("
        << w.reach_azimuth_deg << "): narrow the one or raise the other";
    throw ScenarioError(msg.str());
  }
}

}  // namespace vsgrasp::runs
