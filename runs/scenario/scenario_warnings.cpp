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
  if (s.controller.depth_mode == "apparent_size")
    out.push_back(
        "'controller.depth_mode' apparent_size is the biased depth kept for comparison (docs/control.md: the "
        "static servo settles 4.5-7.8 px off s*); measured, every episode ends joint_limit (with "
        "controller.align_err_px 3 and 20)");
  // the grip's nominal friction: both pads at close_force_n, Bullet's combined coefficient the product of
  // the pad's and the cube's
  const double mu = sim::GripperConfig().pad_friction * s.cube.friction;
  constexpr double kGravity = 9.81;  // m/s^2
  const double share = s.cube.mass_kg * kGravity / (2.0 * mu * s.grasp.close_force_n);
  if (share > 0.15) {
    std::ostringstream w;
    w << "the cube's weight is " << std::fixed << std::setprecision(1) << 100 * share
      << " % of the grip's nominal friction (2 x cube.friction x pad friction x grasp.close_force_n); the "
         "pads' compliant contact holds less than that: measured, 3 % (the defaults) holds, 16 % held 3 of 4 "
         "episodes, 33 % and more dropped every one (docs/scenarios.md)";
    out.push_back(w.str());
  }
  return out;
}

void warn_about(const Scenario& s) {
  for (const std::string& w : scenario_warnings(s))
    std::cerr << "vsgrasp: warning: " << s.source() << ": " << w << "\n";
}

}  // namespace vsgrasp::runs
