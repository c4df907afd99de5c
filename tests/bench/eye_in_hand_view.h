// The eye-in-hand frame the benchmarks render and perceive: sim::World's default scene with the episode
// runner's perception colours, the arm at its top-down home pose, the cube on the tray plane where the
// camera's optical axis meets the top face (yawed, as an episode's tracking frame sees it), and the
// scenario's default camera (60° vertical field of view) at the asked size.
#pragma once

#include "sim/render/scene.h"

namespace vsgrasp::bench {

struct EyeInHandView {
  render::Scene scene;       // World::visual_scene(): every URDF visual, table, tray, cube
  render::Camera camera;     // World::frame_pose("camera_optical"), width × height
  Eigen::Vector3f face_rgb;  // the cube's top-face colour (runs::apply_perception_colours), linear [0, 1]
};

/// Throws std::runtime_error if the optical axis does not point down at the tray (a changed URDF).
EyeInHandView eye_in_hand_view(int width, int height);

}  // namespace vsgrasp::bench
