#include "runs/scenario/scenario_warnings.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "sim/world_config.h"

namespace vsgrasp::runs {

namespace {

/// A sensor value beyond what the scenario's detector takes (measured closed loop, docs/perception.md):
/// "'KEY' VALUE with perception.method DETECTOR: WHY above LIMIT (MEASURED). WHAT HOLDS".
void warn_beyond(std::vector<std::string>& out, const std::string& key, double value, double limit,
                 const std::string& detector, const std::string& why, const std::string& limit_text,
                 const std::string& measured_and_what_holds) {
  if (!(value > limit + 1e-12)) return;
  std::ostringstream w;
  w << "'" << key << "' " << value << " with perception.method " << detector << ": " << why << " above "
    << limit_text << " (" << measured_and_what_holds;
  out.push_back(w.str());
}

/// Pixel noise and motion blur each detector cannot take. Measured on paper.yaml's motion with ibvs
/// (scripts/detector_look_check.sh and its finer points, docs/perception.md):
/// - top_colour: 20/20 grasped at sigma 4, 8/20 at 4.5, 0/20 at 5 (seed 2026; edge_residual, the stage never
///   leaves the approach); 10/10 and 20/20 (seeds 2026, 7) at exposure 0.01 s, 9/10 and 19/20 at 0.015 s,
///   7/10 and 18/20 at 0.02 s (target_lost in the coarse approach, where the hand moves fastest); the model
///   detector on a one-colour cube grasped 20/20 at sigma 5 and 5/5 at 0.02 s
/// - shading: 5/5 at sigma 20, 2/10 at 30, 0/10 at 40 (flat look, seed 2026)
/// - model, lit: 5/5 at sigma 20, 7/10 at 30, 1/10 at 40, 1/5 at 50 (seed 2026); 5/5 at 50 in the flat look
void sensor_warnings(const Scenario& s, std::vector<std::string>& out) {
  const CameraSpec& c = s.camera;
  const std::string& method = s.perception.method;
  if (method == "top_colour") {
    warn_beyond(out, "camera.pixel_noise_std", c.pixel_noise_std, 4.0, "top_colour",
                "the top-colour detector refuses most noisy frames (edge_residual)", "sigma 4",
                "measured on paper.yaml, ibvs, seed 2026: 20/20 grasped at sigma 4, 8/20 at 4.5, 0/20 at 5). "
                "perception.method: model with scene.cube_top_rgb: same holds (20/20 at sigma 5)");
    warn_beyond(out, "camera.exposure_s", c.exposure_s, 0.01, "top_colour",
                "the motion blur frays the top colour's mask while the hand moves and the face is lost",
                "0.01 s",
                "measured on paper.yaml, ibvs: all grasped at 0.01 s, 9/10 and 19/20 at 0.015 s, 7/10 and "
                "18/20 at 0.02 s, seeds 2026 and 7; the rest target_lost). perception.method: model with "
                "scene.cube_top_rgb: same holds (5/5 at 0.02 s)");
  }
  if (method == "shading")
    warn_beyond(
        out, "camera.pixel_noise_std", c.pixel_noise_std, 20.0, "shading",
        "the shading detector loses the top's edges in the noise", "sigma 20",
        "measured on paper.yaml's motion, ibvs, flat look, seed 2026: 5/5 grasped at sigma 20, 2/10 at "
        "30, 0/10 at 40). perception.method: model holds (flat look: 5/5 at sigma 50; lit: 7/10 at 30)");
  if (method == "model" && s.scene.lighting == "lit")
    warn_beyond(
        out, "camera.pixel_noise_std", c.pixel_noise_std, 25.0, "model in a lit scene",
        "the model detector's silhouette frays", "sigma 25",
        "measured on paper.yaml's motion, ibvs, lit with shadows, seed 2026: 5/5 grasped at sigma 20, "
        "7/10 at 30, 1/10 at 40, 1/5 at 50); no detector holds there in a lit scene, while in the flat "
        "look (scene.lighting: flat) the model detector grasped 5/5 at sigma 50");
}

}  // namespace

std::vector<std::string> scenario_warnings(const Scenario& s) {
  std::vector<std::string> out;
  const MotionSpec defaults;
  if (s.motion.type != MotionType::kAccel && s.motion.accel_mps2 != defaults.accel_mps2)
    out.push_back("'motion.accel_mps2' acts on motion.type accel only; with '" + to_string(s.motion.type) +
                  "' it does nothing");
  if (s.motion.type != MotionType::kCircle && s.motion.circle_radius_m != defaults.circle_radius_m)
    out.push_back("'motion.circle_radius_m' acts on motion.type circle only; with '" +
                  to_string(s.motion.type) + "' it does nothing");
  if (s.camera.fov_y_deg < 47.0) {
    std::ostringstream w;
    w << "'camera.fov_y_deg' " << s.camera.fov_y_deg
      << ": the face fits the image at the pre-grasp, but the search (from 0.32 m) and the coarse approach "
         "lose it: measured at 640x480, 40.6-45 deg failed 8 of 8 episodes, 47 and 50 grasped "
         "(docs/scenarios.md)";
    out.push_back(w.str());
  }
  const SceneSpec& sc = s.scene;
  if (s.perception.method == "shading" && sc.lighting == "lit" && sc.shadows && sc.light_mount == "world")
    out.push_back(
        "'perception.method' shading takes the top as the cube's brightest face; the hand's shadow from the "
        "world light breaks it (docs/perception.md: 17 % of lit + shadows views found; measured: every "
        "closed-loop episode target_lost). scene.shadows: false, scene.light_mount: camera or "
        "perception.method: model avoid it");
  sensor_warnings(s, out);
  if (s.controller.depth_mode == "apparent_size")
    out.push_back(
        "'controller.depth_mode' apparent_size is the biased depth kept for comparison (docs/closed_loop.md: "
        "the static servo settles 4.5-7.8 px off s*); measured, every episode ends joint_limit (with "
        "controller.align_err_px 3 and 20)");
  // Coulomb: two jaws pressing with close_force_n each hold a load up to 2 mu F_n (mu: Bullet's combined
  // coefficient, the product of the pad's and the cube's). The lift asks m (g + a_lift), a_lift the lift
  // speed reached within one camera frame; the grip rig measures the slip load within 5 % of 2 mu F_n
  // (sim/test/grip_test.cpp, docs/facts.md)
  const double mu = sim::GripperConfig().pad_friction * s.cube.friction;
  const double g = sim::PhysicsConfig().gravity_mps2;
  const double a_lift = kGraspLiftSpeedMps / camera_frame_period_s(s.camera);
  const double load = s.cube.mass_kg * (g + a_lift), hold = 2.0 * mu * s.grasp.close_force_n;
  if (load > hold) {
    std::ostringstream w;
    w << std::fixed << std::setprecision(2)
      << "the jaws cannot hold the cube in the lift: m (g + a_lift) = " << s.cube.mass_kg << " kg x (" << g
      << " + " << a_lift << ") m/s^2 = " << load << " N > 2 mu F_n = 2 x " << mu << " x "
      << s.grasp.close_force_n << " N = " << hold << " N (mu = cube.friction x pad friction "
      << sim::GripperConfig().pad_friction << ", F_n = grasp.close_force_n, a_lift = the lift's "
      << kGraspLiftSpeedMps << " m/s within one " << 1000 * camera_frame_period_s(s.camera)
      << " ms camera frame); it slides out of the jaws (docs/facts.md). Raise cube.friction or "
         "grasp.close_force_n, or lower cube.mass_kg below "
      << hold / (g + a_lift) << " kg";
    out.push_back(w.str());
  }
  return out;
}

void warn_about(const Scenario& s) {
  for (const std::string& w : scenario_warnings(s))
    std::cerr << "vsgrasp: warning: " << s.source() << ": " << w << "\n";
}

}  // namespace vsgrasp::runs
