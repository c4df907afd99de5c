#include "tests/bench/corner_accuracy.h"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>

#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "control/top_down_ik.h"
#include "perception/corner_detector.h"
#include "perception/image_undistorter.h"
#include "runs/episode/camera_rig.h"
#include "runs/episode/frame_export.h"
#include "runs/report/png_file.h"
#include "runs/scenario/episode_setup.h"
#include "sim/ground_truth.h"
#include "sim/sensor/camera_sensor.h"
#include "sim/world.h"

namespace vsgrasp::bench {
namespace {

// Something in front of the top face: the rendered depth at a 5×5 grid of face points is nearer than the
// face itself (by more than 2 mm).
bool face_occluded(const sim::World& world, const render::Camera& camera, const render::RenderResult& depth) {
  const Eigen::Isometry3d cube = world.cube_pose();
  const Eigen::Vector3d size = world.config().cube.size_m;
  const Eigen::Isometry3d optical_T_world = camera.world_T_optical.inverse();
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const Eigen::Vector3d p_cube((i - 2) * 0.22 * size.x(), (j - 2) * 0.22 * size.y(), 0.5 * size.z());
      const Eigen::Vector3d p_c = optical_T_world * (cube * p_cube);
      const auto uv = project_optical(camera.intrinsics, p_c);
      if (!uv || !in_image(camera.intrinsics, *uv)) continue;
      const int u = static_cast<int>(std::lround(uv->x())), v = static_cast<int>(std::lround(uv->y()));
      const float z = depth.depth_m[static_cast<std::size_t>(v) * depth.width + u];
      if (z > 0 && z < p_c.z() - 0.002) return true;
    }
  return false;
}

}  // namespace

AccuracyRow measure_corner_accuracy(render::Renderer& renderer, const AccuracyCase& c) {
  using Clock = std::chrono::steady_clock;
  const runs::Scenario& s = c.scenario;
  sim::WorldConfig config;
  runs::apply_scene_colours(s.scene, config);
  config.cube.size_m = Eigen::Vector3d(s.cube.size_m[0], s.cube.size_m[1], s.cube.size_m[2]);
  sim::World world(config);
  render::Camera camera;
  camera.intrinsics = runs::camera_intrinsics(s.camera);
  perception::CornerDetector detector(runs::detector_options(s));
  sensor::CameraSensor sensor(camera.intrinsics, runs::sensor_spec(s.camera), c.seed);
  sensor::SensorSpec blur_only;
  blur_only.exposure_s = 1.0;  // the shift is given directly
  sensor::CameraSensor blur(camera.intrinsics, blur_only, c.seed);
  std::optional<perception::ImageUndistorter> undistort;
  if (sensor.spec().distortion.any())
    undistort.emplace(camera.intrinsics, sensor.spec().distortion.coefficients());
  cv::Mat undistorted;

  const control::TopDownIk ik(control::ArmKinematics::rvm2());
  const double top_z = world.tray_top_z_m() + config.cube.size_m.z();
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  AccuracyRow row;
  double sum_sq = 0;
  int corners = 0;
  std::size_t changed = 0, bytes = 0;
  double wall_s = 0;
  int frames = 0;
  for (int trial = 0; row.poses < c.poses && trial < 20 * c.poses; ++trial) {
    // the views of the servo: the hand top-down (the grasp stage's IK) 3–12 cm above the top face over the
    // start band, tilted by up to 3° per joint as the image-Jacobian law leaves it; the cube where the
    // optical axis meets the top-face plane, up to 3 cm off it, any yaw
    const double r = 0.46 + 0.04 * unit(rng), azimuth = 0.52 * unit(rng);
    const Eigen::Vector3d tcp(r * std::cos(azimuth), r * std::sin(azimuth),
                              top_z + 0.075 + 0.045 * unit(rng));
    const control::IkResult solution = ik.solve(tcp, std::numbers::pi * unit(rng));
    if (!solution.ok()) continue;
    Eigen::VectorXd q = solution.q_rad;
    for (int j = 1; j < 4; ++j) q(j) += 0.05 * unit(rng);
    world.set_joint_positions(q);
    camera.world_T_optical = world.frame_pose("camera_optical");
    const Eigen::Vector3d origin = camera.world_T_optical.translation();
    const Eigen::Vector3d axis = camera.world_T_optical.linear().col(2);
    if (axis.z() > -0.3) continue;
    const Eigen::Vector3d hit = origin + axis * ((top_z - origin.z()) / axis.z());
    Eigen::Isometry3d cube = Eigen::Isometry3d::Identity();
    cube.translation() =
        hit + Eigen::Vector3d(0.03 * unit(rng), 0.03 * unit(rng), -0.5 * config.cube.size_m.z());
    cube.linear() =
        Eigen::AngleAxisd(std::numbers::pi * unit(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    world.set_cube_state(cube);
    const auto truth = sim::true_corner_pixels(world, camera);
    bool inside = true;
    for (const auto& t : truth) inside = inside && t && in_image(camera.intrinsics, *t, 5.0);
    if (!inside) continue;
    ++row.poses;

    const runs::EpisodeLight light = runs::draw_episode_light(s.scene, rng());
    render::Scene scene = world.visual_scene();
    scene.lighting = runs::scene_lighting(s.scene, light);
    if (s.scene.lighting == "lit") scene.light_dir = light.direction();
    runs::place_light(s.scene, camera, scene);
    const auto t0 = Clock::now();
    render::RenderResult image = renderer.render(scene, camera, render::RenderOutputs::kRgbAndDepth);
    const std::vector<std::uint8_t> clean = image.rgb;
    Eigen::Vector2d shift = Eigen::Vector2d::Zero();
    if (c.blur_px > 0) {
      const double len = c.blur_px * (0.5 + 0.5 * (unit(rng) + 1.0)), dir = std::numbers::pi * unit(rng);
      shift = Eigen::Vector2d(len * std::cos(dir), len * std::sin(dir));
      blur.apply(image.rgb, shift);
    }
    sensor.apply(image.rgb, Eigen::Vector2d::Zero());  // the scenario's own blur is replaced by blur_px
    perception::RgbImageView seen{image.rgb.data(), image.width, image.height, 0};
    if (undistort) {  // as runs::CameraRig: perception sees the ideal pinhole image of the calibrated lens
      undistort->apply(cv::Mat(image.height, image.width, CV_8UC3, image.rgb.data()), undistorted);
      seen.data = undistorted.data;
    }
    const perception::CornerDetection d =
        detector.detect(seen, camera.world_T_optical.linear().transpose().col(2));
    wall_s += std::chrono::duration<double>(Clock::now() - t0).count();
    ++frames;
    for (std::size_t i = 0; i < clean.size(); ++i) changed += clean[i] != image.rgb[i];
    bytes += clean.size();

    const bool occluded = face_occluded(world, camera, image);
    if (!c.dump_dir.empty() && row.poses <= 20) {
      cv::Mat bgr = runs::to_bgr_image(image);
      for (const auto& t : truth) {
        const cv::Point p(static_cast<int>(std::lround(t->x() + 0.5 * shift.x())),
                          static_cast<int>(std::lround(t->y() + 0.5 * shift.y())));
        cv::drawMarker(bgr, p, cv::Scalar(0, 255, 255), cv::MARKER_CROSS, 12, 1);
      }
      if (d.complete)
        for (const auto& p : d.px)
          cv::circle(bgr,
                     cv::Point(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y()))), 6,
                     cv::Scalar(255, 0, 255), 1);
      std::string label = d.complete ? std::string("found") : std::string(d.reason);
      if (occluded) label += " (occluded)";
      runs::draw_label(bgr, label, 0);
      std::filesystem::create_directories(c.dump_dir);
      runs::write_png_atomically(
          std::filesystem::path(c.dump_dir) / ("view_" + std::to_string(row.poses) + ".png"), bgr);
    }
    if (!occluded) ++row.unoccluded;
    if (!d.complete) continue;
    // a blurred image shows the mean position over the exposure: the truth at mid-exposure
    double worst = 0;
    std::array<double, 4> err{};
    for (int i = 0; i < 4; ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& t : truth) best = std::min(best, (d.px[i] - (*t + 0.5 * shift)).norm());
      err[i] = best;
      worst = std::max(worst, best);
    }
    if (occluded) {
      ++row.found_occluded;
      row.occluded_max_px = std::max(row.occluded_max_px, worst);
      continue;
    }
    ++row.found;
    for (double e : err) sum_sq += e * e;
    corners += 4;
    row.max_px = std::max(row.max_px, worst);
  }
  row.rms_px = corners ? std::sqrt(sum_sq / corners) : std::numeric_limits<double>::quiet_NaN();
  row.ms_per_frame = frames ? 1e3 * wall_s / frames : 0.0;
  row.image_changed = bytes ? static_cast<double>(changed) / bytes : 0.0;
  return row;
}

}  // namespace vsgrasp::bench
