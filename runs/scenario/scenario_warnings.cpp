#include "runs/scenario/scenario_warnings.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "sim/world_config.h"

namespace vsgrasp::runs {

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
  // the top-colour detector's chroma mask frays under pixel noise: paper.yaml, ibvs, 20 episodes of seed
  // 2026, grasped 20 at sigma 4, 8 at 4.5, 0 at 5 (edge_residual: the stage never leaves the approach); the
  // model detector on a one-colour cube grasped 20 at sigma 5
  constexpr double kTopColourMaxNoise = 4.0;
  if (s.perception.method == "top_colour" && s.camera.pixel_noise_std > kTopColourMaxNoise) {
    std::ostringstream w;
    w << "'camera.pixel_noise_std' " << s.camera.pixel_noise_std
      << " with perception.method top_colour: the top-colour detector refuses most noisy frames "
         "(edge_residual) above sigma "
      << kTopColourMaxNoise
      << " (measured on paper.yaml, ibvs, seed 2026: 20/20 grasped at sigma 4, 8/20 at 4.5, 0/20 at 5). "
         "perception.method: model with scene.cube_top_rgb: same holds (20/20 at sigma 5)";
    out.push_back(w.str());
  }
  // the top-colour detector under motion blur: paper.yaml, ibvs, grasped 10/10 and 20/20 (seeds 2026 and 7)
  // at camera.exposure_s 0.01, 9/10 and 19/20 at 0.015, 7/10 and 18/20 at 0.02, every loss target_lost in the
  // coarse approach, where the hand moves fastest; the model detector on a one-colour cube grasped 5/5 at
  // 0.02
  constexpr double kTopColourMaxExposureS = 0.01;
  if (s.perception.method == "top_colour" && s.camera.exposure_s > kTopColourMaxExposureS + 1e-12) {
    std::ostringstream w;
    w << "'camera.exposure_s' " << s.camera.exposure_s
      << " with perception.method top_colour: the motion blur frays the top colour's mask while the hand "
         "moves and the face is lost (measured on paper.yaml, ibvs: all grasped at 0.01 s, 9/10 and 19/20 at "
         "0.015 s, 7/10 and 18/20 at 0.02 s, seeds 2026 and 7; the rest target_lost). perception.method: "
         "model with scene.cube_top_rgb: same holds (5/5 at 0.02 s)";
    out.push_back(w.str());
  }
  // heavy pixel noise on the one-colour cube's detectors (paper.yaml's motion, ibvs, seed 2026): shading
  // grasped 5/5 at sigma 20, 2/10 at 30, 0/10 at 40 (flat look); model in the lit look 5/5 at 20, 7/10 at 30,
  // 1/10 at 40, 1/5 at 50, and 5/5 at 50 in the flat look
  constexpr double kShadingMaxNoise = 20.0, kLitModelMaxNoise = 25.0;
  if (s.perception.method == "shading" && s.camera.pixel_noise_std > kShadingMaxNoise) {
    std::ostringstream w;
    w << "'camera.pixel_noise_std' " << s.camera.pixel_noise_std
      << " with perception.method shading: the shading detector loses the top's edges in the noise above "
         "sigma "
      << kShadingMaxNoise
      << " (measured on paper.yaml's motion, ibvs, flat look, seed 2026: 5/5 grasped at sigma 20, 2/10 at "
         "30, "
         "0/10 at 40). perception.method: model holds (flat look: 5/5 at sigma 50; lit: 7/10 at 30)";
    out.push_back(w.str());
  }
  if (s.perception.method == "model" && sc.lighting == "lit" &&
      s.camera.pixel_noise_std > kLitModelMaxNoise) {
    std::ostringstream w;
    w << "'camera.pixel_noise_std' " << s.camera.pixel_noise_std
      << " with perception.method model in a lit scene: the model detector's silhouette frays above sigma "
      << kLitModelMaxNoise
      << " (measured on paper.yaml's motion, ibvs, lit with shadows, seed 2026: 5/5 grasped at sigma 20, "
         "7/10 at "
         "30, 1/10 at 40, 1/5 at 50); no detector holds there in a lit scene, while in the flat look "
         "(scene.lighting: flat) the model detector grasped 5/5 at sigma 50";
    out.push_back(w.str());
  }
  if (s.controller.depth_mode == "apparent_size")
    out.push_back(
        "'controller.depth_mode' apparent_size is the biased depth kept for comparison (docs/control.md: the "
        "static servo settles 4.5-7.8 px off s*); measured, every episode ends joint_limit (with "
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
