// The sim-side projection, the renderer and the corner detector agree on the real scene: the cube's true
// top corners projected analytically (sim::true_corner_pixels) lie within 1 px of the corners that
// perception::CornerDetector finds in an eye-in-hand frame rendered from sim::World (with the episode
// runner's perception colours). Skips with the EGL error when no EGL context can be created.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <random>

#include "perception/corner_detector.h"
#include "runs/episode/camera_rig.h"
#include "runs/scenario/scenario.h"
#include "sim/ground_truth.h"
#include "sim/render/egl_context.h"
#include "sim/render/renderer.h"
#include "sim/world.h"

namespace vsgrasp {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(CrossProjection, TrueCornerPixelsMatchDetectedCornersOfRenderedWorld) {
  std::unique_ptr<render::Renderer> renderer;
  try {
    renderer = render::Renderer::create();
  } catch (const render::EglError& e) {
    GTEST_SKIP() << "EGL cannot start on this machine, so nothing can be rendered: " << e.what();
  }

  sim::WorldConfig config;
  runs::apply_perception_colours(config);
  sim::World world(config);
  const runs::CameraSpec spec;  // the scenario defaults: 640x480, 60 deg vertical FOV
  render::Camera camera;
  camera.intrinsics = render::Intrinsics::from_vertical_fov(spec.width, spec.height, spec.fov_y_deg * kDeg);
  perception::CornerDetectorOptions detector_options;
  detector_options.face_rgb = config.cube.top_rgb;
  perception::CornerDetector detector(detector_options);

  const Eigen::VectorXd home = Eigen::Map<const Eigen::VectorXd>(config.initial_q.data(), 5);
  const double top_z = world.tray_top_z_m() + config.cube.size_m.z();
  std::mt19937_64 rng(0x5eed0003);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int compared = 0, trials = 0;
  double worst_px = 0, sum_px = 0;
  for (; trials < 40 && compared < 8; ++trials) {
    // a perturbed top-down pose; the cube placed where the optical axis meets the top-face plane
    Eigen::VectorXd q = home;
    q(0) += 0.3 * unit(rng);
    for (int j = 1; j < 4; ++j) q(j) += 0.12 * unit(rng);
    q(4) += 0.8 * unit(rng);
    world.set_joint_positions(q);
    camera.world_T_optical = world.frame_pose("camera_optical");
    const Eigen::Vector3d origin = camera.world_T_optical.translation();
    const Eigen::Vector3d axis = camera.world_T_optical.linear().col(2);
    if (axis.z() > -0.3) continue;
    const Eigen::Vector3d hit = origin + axis * ((top_z - origin.z()) / axis.z());
    Eigen::Isometry3d cube = Eigen::Isometry3d::Identity();
    cube.translation() =
        hit + Eigen::Vector3d(0.02 * unit(rng), 0.02 * unit(rng), -0.5 * config.cube.size_m.z());
    cube.linear() =
        Eigen::AngleAxisd(std::numbers::pi * unit(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    world.set_cube_state(cube);

    const auto truth = sim::true_corner_pixels(world, camera);
    bool inside = true;
    for (const auto& t : truth) {
      inside = inside && t && t->x() > 5 && t->y() > 5 && t->x() < spec.width - 6 && t->y() < spec.height - 6;
    }
    if (!inside) continue;

    const render::RenderResult image =
        renderer->render(world.visual_scene(), camera, render::RenderOutputs::kRgb);
    ASSERT_EQ(image.width, spec.width);
    ASSERT_EQ(image.height, spec.height);
    const perception::RgbImageView view{image.rgb.data(), image.width, image.height, 0};
    const perception::CornerDetection d = detector.detect(view);
    if (!d.complete) continue;  // e.g. a finger in front of the face: the detector refuses, rightly
    ++compared;
    std::array<bool, 4> used{false, false, false, false};
    for (int i = 0; i < 4; ++i) {
      int best = -1;
      double best_px = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 4; ++k) {
        const double e = (d.px[i] - *truth[k]).norm();
        if (e < best_px) best_px = e, best = k;
      }
      EXPECT_LT(best_px, 1.0) << "trial " << trials << ", detected corner " << i << " at "
                              << d.px[i].transpose() << ", nearest true corner " << best << " at "
                              << truth[best]->transpose() << ", q = " << q.transpose();
      EXPECT_FALSE(used[best]) << "trial " << trials << ": two detected corners matched true corner " << best;
      used[best] = true;
      worst_px = std::max(worst_px, best_px);
      sum_px += best_px;
    }
  }
  ASSERT_GE(compared, 5) << "only " << compared << " of " << trials
                         << " eye-in-hand views showed the whole top face; the test scene needs fixing";
  // a half-pixel slip of the pixel-centre convention anywhere (projection, GL matrix, detector) would put
  // every corner ~0.5-0.7 px off: inside the 1 px bound, but not inside this mean
  const double mean_px = sum_px / (4 * compared);
  EXPECT_LT(mean_px, 0.25) << "systematic offset between projected and detected corners";
  std::printf(
      "%d rendered eye-in-hand views compared (%d poses tried), corner distance mean %.3f px, worst %.3f "
      "px\n",
      compared, trials, mean_px, worst_px);
}

}  // namespace
}  // namespace vsgrasp
