#include "runs/scenario/scenario_keys.h"

#include <functional>
#include <stdexcept>
#include <utility>

#include "common/enum_names.h"
#include "control/ibvs_controller.h"
#include "learning/firl_learner.h"
#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {
namespace {

ScenarioKey entry(std::string key, KeyType type, std::string meaning) {
  ScenarioKey k;
  k.key = std::move(key);
  k.type = type;
  k.meaning = std::move(meaning);
  return k;
}

ScenarioKey ranged(std::string key, KeyType type, std::string unit, double lo, double hi,
                   std::string meaning) {
  ScenarioKey k = entry(std::move(key), type, std::move(meaning));
  k.unit = std::move(unit);
  k.lo = lo;
  k.hi = hi;
  return k;
}

ScenarioKey number(std::string key, std::string unit, double lo, double hi, std::string meaning) {
  return ranged(std::move(key), KeyType::kNumber, std::move(unit), lo, hi, std::move(meaning));
}

ScenarioKey whole(std::string key, std::string unit, int lo, int hi, std::string meaning) {
  return ranged(std::move(key), KeyType::kInteger, std::move(unit), lo, hi, std::move(meaning));
}

ScenarioKey flag(std::string key, std::string meaning) {
  return entry(std::move(key), KeyType::kBoolean, std::move(meaning));
}

ScenarioKey choice(std::string key, std::vector<std::string> choices, std::string meaning) {
  ScenarioKey k = entry(std::move(key), KeyType::kChoice, std::move(meaning));
  k.choices = std::move(choices);
  return k;
}

ScenarioKey interval(std::string key, std::string unit, double lo, double hi, std::string meaning) {
  return ranged(std::move(key), KeyType::kInterval, std::move(unit), lo, hi, std::move(meaning));
}

ScenarioKey numbers(std::string key, std::string unit, std::size_t count, double lo, double hi,
                    std::string meaning) {
  ScenarioKey k = ranged(std::move(key), KeyType::kNumbers, std::move(unit), lo, hi, std::move(meaning));
  k.count = count;
  return k;
}

/// `word` or a list of `count` numbers.
ScenarioKey numbers_or_word(std::string key, std::string unit, std::size_t count, std::string word, double lo,
                            double hi, std::string meaning) {
  ScenarioKey k = numbers(std::move(key), std::move(unit), count, lo, hi, std::move(meaning));
  k.type = KeyType::kNumbersOrWord;
  k.word = std::move(word);
  return k;
}

void add_top_level_keys(const std::function<void(ScenarioKey)>& add) {
  add(entry("name", KeyType::kName, "the scenario's name, written to summary.json")
          .with_note("names the default output folder `out/<name>`"));
  add(number("episode_timeout_s", "s", 1.0, 600.0, "the episode ends as timeout after this"));
}

void add_cube_keys(const std::function<void(ScenarioKey)>& add) {
  add(numbers("cube.size_m", "m", 3, 0.01, 0.058,
              "the cube's edge lengths x, y, z (the jaws open to 60 mm)"));
  add(number("cube.mass_kg", "kg", 0.005, 2.0, "the cube's mass")
          .with_note("a cube too heavy for the grip warns (below)"));
  add(number("cube.friction", "", 0.05, 3.0, "Bullet friction coefficient of the cube"));
  add(interval("cube.yaw_deg", "deg", -180.0, 180.0, "initial yaw about z, drawn per episode"));
}

void add_motion_keys(const std::function<void(ScenarioKey)>& add) {
  add(choice("motion.type", names_of(kMotionTypeNames), "the tray's path (the cube rides on the tray)"));
  add(interval("motion.speed_mps", "m/s", 0.0, 0.2,
               "line/accel: initial speed; circle: speed along the circle"));
  add(interval("motion.direction_deg", "deg", -360.0, 360.0,
               "heading in world XY, drawn per episode (circle: the initial tangent)"));
  add(number("motion.accel_mps2", "m/s^2", 0.0, 0.1, "accel only: the acceleration along the heading")
          .with_note("set without `motion.type: accel` it does nothing and warns"));
  add(number("motion.circle_radius_m", "m", 0.01, 0.2,
             "circle only: the radius; the centre lies to the left of the heading, counter-clockwise")
          .with_note("set without `motion.type: circle` it does nothing and warns"));
}

void add_workspace_keys(const std::function<void(ScenarioKey)>& add) {
  add(interval("workspace.start_radius_m", "m", 0.3, 0.6, "cube start, distance from the J1 axis")
          .with_constraint("inside `workspace.reach_radius_m`"));
  add(interval("workspace.start_azimuth_deg", "deg", -140.0, 140.0,
               "cube start, angle about the J1 axis from +x")
          .with_constraint("within ±`workspace.reach_azimuth_deg`"));
  add(interval("workspace.reach_radius_m", "m", 0.3, 0.6, "the cube's path must stay in this band ...")
          .with_constraint("inside the arm's top-down reach (below)"));
  add(number("workspace.reach_azimuth_deg", "deg", 0.0, 140.0, "... and within +- this azimuth ...")
          .with_constraint("inside the arm's J1 range (below)"));
  add(number("workspace.path_check_s", "s", 0.0, 600.0,
             "... for this long; start and heading are redrawn until it does (boundary redraw)"));
  add(choice("workspace.boundary", {"redraw", "shuttle"}, "what keeps the cube in reach")
          .with_note("`redraw`: the path check above (at 50 mm/s only ≈ 4 % of draws pass and only "
                     "near-tangential headings run: summary.json's `draws_per_episode` and "
                     "`heading_deg_histogram` show it); `shuttle` (`motion.type: line` only): no path check, "
                     "the tray reverses instantly where the line through the start leaves the reach band (a "
                     "shuttle table), so every drawn heading runs; a draw is redrawn only if that stroke is "
                     "under 2 cm"));
}

void add_camera_keys(const std::function<void(ScenarioKey)>& add) {
  add(whole("camera.width", "px", 64, 4096, "image width"));
  add(whole("camera.height", "px", 48, 4096, "image height"));
  add(number("camera.fov_y_deg", "deg", 10.0, 120.0,
             "vertical field of view; square pixels, centred principal point")
          .with_constraint("wide enough to see the whole top face from the pre-grasp (≈ 40.5° at 640×480)")
          .with_note("below 47° a warning (below)"));
  add(number("camera.rate_hz", "Hz", 1.0, 240.0,
             "frame rate; the period is rounded to whole physics steps (240 Hz)"));
  add(number("camera.pixel_noise_std", "grey levels", 0.0, 50.0,
             "Gaussian noise per channel (the simple model, applied before the sensor model)")
          .with_note(
              "above 4 with `perception.method: top_colour` a warning (that detector fails there: 8/20 "
              "grasped at 4.5, 0/20 at 5; the model detector on a one-colour cube holds)"));
  add(number("camera.exposure_s", "s", 0.0, 0.1,
             "motion blur: the image integrates the motion over [t - exposure, t]")
          .with_constraint("≤ the camera period")
          .with_note("docs/sensor.md"));
  add(numbers("camera.distortion", "", 5, -1.0, 1.0,
              "lens distortion k1, k2, p1, p2, k3 (OpenCV's model); perception undistorts with the same "
              "(calibrated) values")
          .with_constraint("the lens map one-to-one over the image"));
  add(flag("camera.shot_noise", "Poisson shot noise of the collected electrons (grey level x gain)"));
  add(number("camera.gain_e_per_dn", "e-/grey level", 0.1, 1000.0, "electrons per grey level"));
  add(number("camera.read_noise_e", "e-", 0.0, 10000.0,
             "Gaussian read noise (in grey levels: read_noise_e / gain_e_per_dn)"));
}

void add_scene_keys(const std::function<void(ScenarioKey)>& add) {
  add(choice(
          "scene.lighting", {"flat", "lit"},
          "lit: per-pixel Lambert + Blinn-Phong with shadows; flat: one colour per face, lit per vertex by a "
          "fixed light")
          .with_note("docs/render.md; flat is the published figures' look, which every shipped scenario but "
                     "realistic.yaml sets"));
  add(choice("scene.light_mount", {"world", "camera"},
             "lit: world, a directional light fixed in the cell; camera, a point light on the camera (a ring "
             "light round the lens) that moves with the hand")
          .with_note(
              "`world` uses the elevation, azimuth and intensity below; `camera`'s shadows fall behind "
              "what the camera sees (intensity drawn as below; elevation and azimuth unused)"));
  add(numbers("scene.light_offset_m", "m", 3, -0.2, 0.2,
              "light_mount camera: the light's position in the camera's optical frame (x right, y down, z "
              "forward)"));
  add(interval("scene.light_elevation_deg", "deg", 5.0, 90.0,
               "lit: the light's elevation above the table, drawn per episode"));
  add(interval("scene.light_azimuth_deg", "deg", -360.0, 360.0,
               "lit: where the light comes from, about z from +x, drawn per episode"));
  add(interval("scene.light_intensity", "", 0.0, 3.0,
               "lit: scale of the diffuse and specular terms, drawn per episode"));
  add(number("scene.ambient", "", 0.0, 1.0, "lit: ambient coefficient")
          .with_note("0 fails nearly every episode (below)"));
  add(number("scene.diffuse", "", 0.0, 2.0, "lit: diffuse coefficient"));
  add(number("scene.specular", "", 0.0, 2.0, "lit: Blinn-Phong highlight strength")
          .with_note("2 fails every episode (below)"));
  add(number("scene.shininess", "", 1.0, 1000.0, "lit: Blinn-Phong highlight exponent"));
  add(flag("scene.shadows", "lit: shadows from the light (shadow map)"));
  add(whole("scene.shadow_map_size", "texels", 256, 4096, "lit: shadow map texels per side")
          .with_note("512 saves ≈ 1.3 ms per 640×480 frame on llvmpipe; below 512 shadow edges bleed"));
  add(numbers("scene.cube_rgb", "linear RGB", 3, 0.0, 1.0, "the cube's colour"));
  add(numbers_or_word("scene.cube_top_rgb", "linear RGB", 3, "same", 0.0, 1.0,
                      "the +z face's own colour; same: a one-colour cube")
          .with_note("the published figures use [0.1, 0.8, 0.2], a green top"));
  add(numbers("scene.tray_rgb", "linear RGB", 3, 0.0, 1.0, "the tray's colour"));
  add(numbers("scene.table_rgb", "linear RGB", 3, 0.0, 1.0, "the table's colour"));
}

void add_perception_keys(const std::function<void(ScenarioKey)>& add) {
  add(choice("perception.method", {"top_colour", "shading", "model"},
             "the corner detector (docs/perception.md)")
          .with_note(
              "top_colour segments `scene.cube_top_rgb` (its chromaticity must differ from the cube's, "
              "tray's and table's by ≥ 0.14; in a lit scene so must its whitened shades up to 60 % of "
              "the way to grey, which the detector then accepts as the top); shading needs a one-colour "
              "cube (`scene.cube_top_rgb: same`): the cube's silhouette by `scene.cube_rgb` (≥ 0.14 from "
              "the tray's and table's) and the top face as its lit face (light from above); model fits "
              "the cube (`cube.size_m`) to that silhouette with the camera attitude from the arm's joint "
              "readings — shadows on the cube do not matter; needs `scene.cube_top_rgb: same`"));
}

void add_grasp_keys(const std::function<void(ScenarioKey)>& add) {
  add(number("grasp.approach_height_m", "m", 0.02, 0.3, "TCP height above the cube top before the descent")
          .with_constraint(
              "the reach band inside the arm's reach (below: up to ≈ 0.20 m for the default band)"));
  add(number("grasp.descend_speed_mps", "m/s", 0.005, 0.3, "the descent's speed"));
  add(number("grasp.lift_m", "m", 0.01, 0.2, "how far the grasped cube is lifted"));
  add(number("grasp.hold_s", "s", 0.5, 30.0, "the hold after the lift")
          .with_note(
              "the judge watches the whole hold; only it declares success (0 would be a success nobody "
              "watched)"));
  add(number("grasp.close_force_n", "N", 1.0, 40.0, "the jaws' force limit")
          .with_constraint("≤ the URDF finger joints' effort (15 N in rvm2.urdf)")
          .with_note("above the URDF effort the world would cap it silently, so a run refuses it (exit 2); 1 "
                     "drops every episode (below)"));
  add(number("grasp.close_time_s", "s", 0.1, 10.0, "the jaws close for this long")
          .with_note("a fixed wait, not a limit: the lift starts after it; the tray keeps moving under the "
                     "closing hand"));
}

void add_judge_keys(const std::function<void(ScenarioKey)>& add) {
  add(number("judge.min_finger_force_n", "N", 0.0, 50.0, "a finger touches with at least this normal force")
          .with_constraint("< `grasp.close_force_n`"));
  add(number("judge.opposing_dot", "", -0.999, 0.0, "contact normals must satisfy n_L . n_R below this")
          .with_note("−1 would need exactly antiparallel normals"));
  add(number("judge.lift_tolerance_m", "m", 0.0005, 0.05, "the cube must rise by lift_m minus this"));
  add(number("judge.max_slip_m", "m", 0.0005, 0.05,
             "cube motion relative to the TCP allowed during the hold"));
}

void add_controller_keys(const std::function<void(ScenarioKey)>& add) {
  add(choice("controller.variant", names_of(control::kIbvsVariantNames), "the IBVS law (docs/closed_loop.md)")
          .with_note("`--predictor none` forces `plain`, the lagging baseline"));
  add(number("controller.gain_per_s", "1/s", 0.1, 50.0, "lambda, the IBVS gain"));
  add(choice("controller.depth_mode", names_of(control::kDepthModeNames),
             "the depth in the interaction matrix")
          .with_note("per-corner back-projection / one Z from apparent size / Z*_i; `apparent_size` warns "
                     "(its biased depth, docs/closed_loop.md: every episode `joint_limit`)"));
  add(number("controller.speed_fraction", "", 0.05, 1.0,
             "whole-vector saturation at this fraction of Table 1"));
  add(number("controller.align_err_px", "px", 0.1, 100.0,
             "track -> descend when eq. (14) stays below this ..."));
  add(whole("controller.align_frames", "frames", 1, 1000, "... for this many frames in a row"));
  add(number("controller.coarse_to_track_px", "px", 1.0, 1000.0,
             "position-based approach -> IBVS below this error"));
  add(flag("controller.servo_from_first_view",
           "true: the search hands over to the servo (track) at the first full view of the face when its "
           "error "
           "is below coarse_to_track_px, with no coarse approach")
          .with_note("`vsgrasp fig6-episode` sets it with `coarse_to_track_px: 1000` (docs/firl.md)"));
  add(number("controller.visual_min_height_m", "m", 0.005, 0.25,
             "IBVS descent down to this TCP height above the face, then predict-only")
          .with_constraint("< `grasp.approach_height_m`"));
  add(number("controller.target_lost_s", "s", 0.02, 60.0,
             "face unseen this long before the descent: target_lost"));
  add(number("controller.search_timeout_s", "s", 0.1, 600.0, "no face found this long: target_lost"));
  add(number("controller.lead_s", "s", 0.0, 1.0,
             "look-ahead of the position targets of the coarse approach, the blind descent and its close on "
             "the estimated cube motion")
          .with_note("interception aims one frame ahead, docs/closed_loop.md"));
  add(flag(
      "controller.intercept",
      "meet a fast cube by interception (docs/closed_loop.md); false: track and descend at every speed"));
  add(number("controller.intercept_min_speed_mps", "m/s", 0.0, 1.0,
             "intercept once the estimated speed minus 2 sigma stays above this for 10 views"));
  add(number("controller.intercept_descend_speed_mps", "m/s", 0.01, 0.5, "the interception's descent"));
  add(number("controller.intercept_max_sigma_m", "m", 0.0005, 0.1,
             "a meeting point less certain than this: track instead"));
}

void add_controller_kalman_keys(const std::function<void(ScenarioKey)>& add) {
  add(number("controller.kalman.process_std_pxps2", "px/s^2", 1e-3, 1e4,
             "sqrt(W) of the constant-acceleration filter (docs/design.md §7)"));
  add(number("controller.kalman.measurement_std_px", "px", 1e-3, 100.0, "sqrt(V) of the filter"));
  add(whole("controller.kalman.max_missed_frames", "frames", 0, 1000,
            "a corner track survives this many frames without a measurement"));
}

void add_controller_firl_keys(const std::function<void(ScenarioKey)>& add) {
  add(choice("controller.firl.rule", names_of(learning::kLearningRuleNames),
             "paper: eq. (7)-(13) verbatim; srv: Gullapalli's stochastic real-valued rule")
          .with_note("`--rule` overrides"));
  add(whole("controller.firl.n_units", "", 5, 200, "N, fully connected units (8 inputs, 5 outputs fixed)"));
  add(choice(
          "controller.firl.inputs", {"errors", "errors_and_velocity"},
          "errors: the paper's 8 inputs (predicted corner errors); errors_and_velocity: 16, the 8 errors and "
          "then each corner's Kalman image velocity against ds*/dt")
          .with_note(
              "a variant, docs/firl.md; its own weights, looked for at "
              "`assets/firl/<rule>_velocity.weights`: none are shipped, so give `--weights FILE` from a "
              "`vsgrasp train --set controller.firl.inputs=errors_and_velocity`, or `--weights untrained`"));
  add(number("controller.firl.input_scale_px", "px", 0.1, 1000.0,
             "net input = (s - s*) / this, per corner coordinate"));
  add(number("controller.firl.velocity_scale_pxps", "px/s", 0.1, 100000.0,
             "errors_and_velocity: velocity input = (ds/dt - ds*/dt) / this"));
  add(number("controller.firl.output_speed_fraction", "", 0.01, 1.0,
             "a net output of +-1 commands this fraction of each joint's Table 1 speed"));
  add(number("controller.firl.learning_rate", "", 1e-9, 1.0, "eta of eq. (13) / of the SRV update"));
  add(choice("controller.firl.sigma_schedule", {"eq8", "constant"},
             "sigma of eq. (8) clipped to [sigma_min, sigma_max], or constant sigma (both rules)")
          .with_constraint("`constant` needs `rule: srv`"));
  add(number("controller.firl.sigma", "", 0.0, 1.0, "sigma when sigma_schedule: constant"));
  add(number("controller.firl.sigma_min", "", 0.0, 1.0, "lower clip of eq. (8)'s sigma (output units)")
          .with_constraint("≤ `sigma_max`"));
  add(number("controller.firl.sigma_max", "", 0.0, 10.0, "upper clip of eq. (8)'s sigma"));
  add(number("controller.firl.baseline_rate", "", 1e-6, 1.0,
             "srv: rate of the running reinforcement baseline"));
  add(number("controller.firl.max_update_norm", "", 1e-9, 1e6, "clip of |dW| per step")
          .unset_by_default("srv 0.01, paper none"));
  add(number("controller.firl.max_abs_weight", "", 1e-3, 1e6,
             "a weight beyond this ends the episode learner_diverged")
          .with_note("a weights file already holding one is refused (exit 2)"));
  add(number("controller.firl.init_weight_std", "", 0.0, 10.0,
             "W ~ N(0, s^2) of a fresh net (output rows start at 0)"));
  add(number("controller.firl.fallback_err_px", "px", 1.0, 1000.0,
             "eq. (14) above this while the net servoes: reinforcement -1 and back to the coarse approach"));
  add(number("controller.firl.reinforcement_scale", "", 0.01, 100.0,
             "r = clamp(scale * critic(e, de), -1, 1)")
          .with_note("the fall-back's external −1 is used as it is"));
  add(whole("controller.firl.credit_delay_steps", "steps", 1, 50,
            "r(t) credits the action emitted this many learning steps (camera frames) before")
          .unset_by_default("srv 1, paper 5")
          .with_note(
              "the paper rule learns with 5 and not with 1 (docs/firl.md, \"The paper rule, studied\")"));
}

void add_clutter_keys(const std::function<void(ScenarioKey)>& add) {
  add(whole("clutter.boxes", "", 0, 3, "boxes besides the cube on the table, drawn per episode (0: none)")
          .with_note("their draws come from a random stream of their own: the cube's start, yaw, heading and "
                     "speed are those of `clutter.boxes: 0` (docs/sim.md, \"Clutter\")"));
  add(choice("clutter.colour", {"other", "cube"},
             "other: the colour `clutter.rgb`; cube: the cube's own colours (scene.cube_rgb, its top "
             "scene.cube_top_rgb)")
          .with_note("`cube` is the detectors' hard case (docs/perception.md, \"Distractors\")"));
  add(numbers("clutter.rgb", "linear RGB", 3, 0.0, 1.0, "colour other: the boxes' colour")
          .with_constraint("≥ 0.14 in chromaticity from `scene.cube_rgb` and `scene.cube_top_rgb` (in a lit "
                           "scene from their whitened shades too)"));
  add(choice(
      "clutter.motion", {"static", "line"},
      "static: each box rests on the table (a dynamic body the hand can push); line: each box "
      "slides along a straight line of its own, heading drawn per episode (kinematic, like the tray)"));
  add(interval("clutter.speed_mps", "m/s", 0.0, 0.2, "motion line: the boxes' speed, drawn per episode"));
  add(numbers("clutter.size_m", "m", 3, 0.01, 0.1, "each box's edge lengths x, y, z"));
  add(interval(
          "clutter.distance_m", "m", 0.05, 0.6,
          "each box's centre distance from the cube's start, drawn per episode (with its bearing and yaw)")
          .with_note(
              "a draw whose box would touch the tray (0.30 × 0.30 m, centred on the cube's start) or "
              "another box, or leave the table, within `workspace.path_check_s` is redrawn; a distance "
              "no draw in 1000 fits is refused (exit 2)"));
  add(number("clutter.mass_kg", "kg", 0.005, 2.0, "motion static: each box's mass"));
}

std::vector<ScenarioKey> make_table() {
  std::vector<ScenarioKey> t;
  const std::function<void(ScenarioKey)> add = [&t](ScenarioKey k) { t.push_back(std::move(k)); };
  add_top_level_keys(add);
  add_cube_keys(add);
  add_motion_keys(add);
  add_workspace_keys(add);
  add_camera_keys(add);
  add_scene_keys(add);
  add_perception_keys(add);
  add_grasp_keys(add);
  add_judge_keys(add);
  add_controller_keys(add);
  add_controller_kalman_keys(add);
  add_controller_firl_keys(add);
  add_clutter_keys(add);
  return t;
}

}  // namespace

const std::vector<ScenarioKey>& scenario_keys() {
  static const std::vector<ScenarioKey> table = make_table();
  return table;
}

const ScenarioKey& scenario_key(const std::string& dotted) {
  for (const ScenarioKey& k : scenario_keys())
    if (k.key == dotted) return k;
  throw std::logic_error("scenario key '" + dotted +
                         "' is read but missing from runs/scenario/scenario_keys.cpp");
}

std::string type_text(const ScenarioKey& k) {
  switch (k.type) {
    case KeyType::kNumber:
      return "float";
    case KeyType::kInteger:
      return "int";
    case KeyType::kBoolean:
      return "bool";
    case KeyType::kChoice:
      return "choice";
    case KeyType::kName:
      return "name";
    case KeyType::kInterval:
      return "interval";
    case KeyType::kNumbers:
      return std::to_string(k.count) + " floats";
    case KeyType::kNumbersOrWord:
      return std::to_string(k.count) + " floats or '" + k.word + "'";
  }
  throw std::logic_error("scenario key '" + k.key + "' has no type");
}

std::string allowed_text(const ScenarioKey& k) {
  switch (k.type) {
    case KeyType::kNumber:
    case KeyType::kInteger:
    case KeyType::kInterval:
      return range_text(k.lo, k.hi);
    case KeyType::kNumbers:
    case KeyType::kNumbersOrWord:
      return "each " + range_text(k.lo, k.hi);
    case KeyType::kBoolean:
      return "true, false";
    case KeyType::kChoice: {
      std::string text;
      for (const auto& c : k.choices) text += (text.empty() ? "" : ", ") + c;
      return text;
    }
    case KeyType::kName:
      return "1-100 of A-Z a-z 0-9 . _ + -, not . or ..";
  }
  throw std::logic_error("scenario key '" + k.key + "' has no type");
}

}  // namespace vsgrasp::runs
