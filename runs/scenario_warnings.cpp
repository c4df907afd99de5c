#include "runs/scenario_warnings.h"

#include <iostream>
#include <sstream>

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
  const SceneSpec& sc = s.scene;
  if (s.perception.method == "shading" && sc.lighting == "lit" && sc.shadows && sc.light_mount == "world")
    out.push_back(
        "'perception.method' shading takes the top as the cube's brightest face; the hand's shadow from the "
        "world light breaks it (docs/perception.md: 17 % of lit + shadows views found; measured: every "
        "closed-loop episode target_lost). scene.shadows: false, scene.light_mount: camera or "
        "perception.method: model avoid it");
  if (s.controller.depth_mode == "apparent_size") {
    std::ostringstream w;
    w << "'controller.depth_mode' apparent_size is the biased depth kept for comparison (docs/control.md): "
         "the static servo settles 4.5-7.8 px off s*, above controller.align_err_px "
      << s.controller.align_err_px << ", so episodes do not reach the descent (measured: every episode ends "
      << "joint_limit)";
    out.push_back(w.str());
  }
  return out;
}

void warn_about(const Scenario& s) {
  for (const std::string& w : scenario_warnings(s))
    std::cerr << "vsgrasp: warning: " << s.source() << ": " << w << "\n";
}

}  // namespace vsgrasp::runs
