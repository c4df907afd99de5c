#include "tests/bench/eye_in_hand_view.h"

#include <numbers>
#include <stdexcept>

#include "runs/episode/camera_rig.h"
#include "runs/scenario/scenario.h"
#include "sim/world.h"

namespace vsgrasp::bench {

EyeInHandView eye_in_hand_view(int width, int height) {
  sim::WorldConfig config;
  runs::apply_perception_colours(config);
  sim::World world(config);  // at config.initial_q, the home pose
  EyeInHandView view;
  const runs::CameraSpec spec;
  view.camera.intrinsics =
      render::Intrinsics::from_vertical_fov(width, height, spec.fov_y_deg * std::numbers::pi / 180.0);
  view.camera.world_T_optical = world.frame_pose("camera_optical");
  // the cube where the optical axis meets its top-face plane, slightly off-centre and yawed
  const Eigen::Vector3d origin = view.camera.world_T_optical.translation();
  const Eigen::Vector3d axis = view.camera.world_T_optical.linear().col(2);
  const double top_z = world.tray_top_z_m() + config.cube.size_m.z();
  if (axis.z() > -0.3)
    throw std::runtime_error("eye_in_hand_view: the camera does not look down at the home pose");
  Eigen::Isometry3d cube = Eigen::Isometry3d::Identity();
  cube.translation() = origin + axis * ((top_z - origin.z()) / axis.z()) +
                       Eigen::Vector3d(0.01, -0.005, -0.5 * config.cube.size_m.z());
  cube.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  world.set_cube_state(cube);
  view.scene = world.visual_scene();
  view.face_rgb = config.cube.top_rgb;
  return view;
}

}  // namespace vsgrasp::bench
