#include "runs/episode/camera_rig.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "common/normal_quantiles.h"
#include "sim/ground_truth.h"

namespace vsgrasp::runs {
namespace {

/// Adds N(0, std_grey²) to every channel and rounds back to 8 bits; four draws per 64-bit word of `rng`.
/// ≈ 2 ns per value (a Box–Muller draw per value cost ≈ 20× the render at 640×480).
void add_noise(std::vector<std::uint8_t>& rgb, double std_grey, std::mt19937_64& rng) {
  if (std_grey <= 0) return;
  const std::array<float, 65536>& q = vsgrasp::normal_quantiles();
  const float s = static_cast<float>(std_grey);
  std::uint64_t word = 0;
  int left = 0;
  for (auto& c : rgb) {
    if (left == 0) {
      word = rng();
      left = 4;
    }
    const float v = static_cast<float>(c) + s * q[word & 0xffffu];
    word >>= 16;
    --left;
    // round half up without a libm call: v > −256 for every σ the scenario allows (≤ 50, |q| < 4.3)
    c = static_cast<std::uint8_t>(std::clamp(static_cast<int>(v + 256.5f) - 256, 0, 255));
  }
}

/// Looks at the middle of the workspace from the front-left, above the table.
render::Camera overview_camera(const render::Intrinsics& k) {
  const Eigen::Vector3d eye(0.90, 0.60, 0.62), target(0.40, 0.0, 0.20);
  const Eigen::Vector3d z = (target - eye).normalized();                     // optical forward
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();  // image right
  const Eigen::Vector3d y = z.cross(x);                                      // image down
  render::Camera cam;
  cam.intrinsics = k;
  cam.world_T_optical.linear().col(0) = x;
  cam.world_T_optical.linear().col(1) = y;
  cam.world_T_optical.linear().col(2) = z;
  cam.world_T_optical.translation() = eye;
  return cam;
}

/// The partial view for the search (perception::FaceBlob): a face-coloured blob without four corners.
perception::FaceBlob face_blob(const perception::CornerDetection& d) {
  perception::FaceBlob b;
  if (d.complete || d.status == perception::FaceStatus::kNotFound || d.outline.empty()) return b;
  // area centroid of the convex hull (shoelace); the vertex mean for a degenerate hull
  const auto& p = d.outline;
  double a2 = 0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero(), mean = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d& u = p[i];
    const Eigen::Vector2d& v = p[(i + 1) % p.size()];
    const double cr = u.x() * v.y() - u.y() * v.x();
    a2 += cr;
    c += cr * (u + v);
    mean += u;
  }
  b.centroid_px = std::abs(a2) > 1e-9 ? Eigen::Vector2d(c / (3.0 * a2)) : Eigen::Vector2d(mean / p.size());
  b.seen = true;
  b.cut_by_border = d.status == perception::FaceStatus::kCutByBorder;
  b.area_px = d.area_px;
  return b;
}

Eigen::Vector3f rgb_of(const std::vector<double>& rgb) {
  return Eigen::Vector3d(rgb[0], rgb[1], rgb[2]).cast<float>();
}

}  // namespace

void apply_scene_colours(const SceneSpec& scene, sim::WorldConfig& c) {
  c.cube.rgb = rgb_of(scene.cube_rgb);
  c.cube.top_rgb = scene.cube_top_rgb.empty() ? c.cube.rgb : rgb_of(scene.cube_top_rgb);
  c.tray.rgb = rgb_of(scene.tray_rgb);
  c.table.rgb = rgb_of(scene.table_rgb);
}

void apply_perception_colours(sim::WorldConfig& c) { apply_scene_colours(published_look(), c); }

void place_light(const SceneSpec& scene, const render::Camera& camera, render::Scene& frame) {
  if (frame.lighting.type != render::LightType::kPoint) return;
  const auto& o = scene.light_offset_m;
  frame.lighting.position_m = camera.world_T_optical * Eigen::Vector3d(o[0], o[1], o[2]);
}

render::Lighting scene_lighting(const SceneSpec& scene, const EpisodeLight& light) {
  render::Lighting l;
  if (scene.lighting != "lit") return l;  // flat: the renderer's fixed per-vertex shading
  l.mode = render::LightingMode::kLit;
  l.intensity = static_cast<float>(light.intensity);
  l.ambient = static_cast<float>(scene.ambient);
  l.diffuse = static_cast<float>(scene.diffuse);
  l.specular = static_cast<float>(scene.specular);
  l.shininess = static_cast<float>(scene.shininess);
  l.shadows = scene.shadows;
  l.shadow_map_size = scene.shadow_map_size;
  if (scene.light_mount == "camera") l.type = render::LightType::kPoint;  // placed per frame (place_light)
  return l;
}

perception::CornerDetectorOptions detector_options(const Scenario& scenario) {
  perception::CornerDetectorOptions options;
  const SceneSpec& scene = scenario.scene;
  const double sx = scenario.cube.size_m[0], sy = scenario.cube.size_m[1];
  if (scenario.perception.method == "shading") {
    options.method = perception::CornerMethod::kShading;
    options.shading.object_rgb = rgb_of(scene.cube_rgb);
    options.shading.top_aspect = std::max(sx, sy) / std::min(sx, sy);
  } else if (scenario.perception.method == "model") {
    options.method = perception::CornerMethod::kModel;
    options.shading.object_rgb = rgb_of(scene.cube_rgb);
    options.model.intrinsics = camera_intrinsics(scenario.camera);
    options.model.cube_size_m = Eigen::Vector3d(sx, sy, scenario.cube.size_m[2]);
  } else {
    options.face_rgb = rgb_of(scene.cube_top_rgb);
    if (scene.lighting == "lit") {
      options.max_whitening = kLitTopColourWhitening;  // white ambient light and highlights
      options.occluder_grey_tolerance = 0.07;          // shadows and dim sides are dark but coloured
    }
  }
  // the cube rides on the tray (a cell knows its fixtures): with other boxes on the table, a face-sized
  // blob seen off the tray is none; without them, the detectors are as they were
  if (scenario.clutter.boxes > 0) options.support_rgb = rgb_of(scene.tray_rgb);
  return options;
}

CameraRig::CameraRig(render::Renderer* renderer, const Scenario& scenario, const EpisodeLight& light,
                     std::uint64_t seed, const control::ArmKinematics& arm)
    : renderer_(renderer),
      arm_(arm),
      spec_(scenario.camera),
      scene_spec_(scenario.scene),
      intrinsics_(camera_intrinsics(scenario.camera)),
      lighting_(scene_lighting(scenario.scene, light)),
      light_dir_(scenario.scene.lighting == "lit" ? light.direction() : render::Scene{}.light_dir),
      detector_(detector_options(scenario)),
      noise_rng_(seed ^ 0x6a09e667f3bcc909ULL),
      sensor_(intrinsics_, sensor_spec(scenario.camera), seed) {
  if (sensor_.spec().distortion.any())
    undistort_.emplace(intrinsics_, sensor_.spec().distortion.coefficients());
}

Eigen::Vector2d CameraRig::exposure_shift(const sim::World& world, const render::Camera& camera) {
  const Eigen::Isometry3d cube = world.cube_pose();
  const Eigen::Vector3d top = cube * Eigen::Vector3d(0, 0, 0.5 * world.config().cube.size_m.z());
  Eigen::Vector2d shift = Eigen::Vector2d::Zero();
  if (previous_camera_) {
    const auto now = project_optical(intrinsics_, camera.world_T_optical.inverse() * top);
    const auto before = project_optical(intrinsics_, previous_camera_->inverse() * previous_top_);
    if (now && before)
      shift = sensor::exposure_shift_px(*now, *before, camera_frame_period_s(spec_), spec_.exposure_s);
  }
  previous_camera_ = camera.world_T_optical;
  previous_top_ = top;
  return shift;
}

const CameraFrame& CameraRig::capture(const sim::World& world) {
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  };
  const auto t0 = Clock::now();
  frame_.time_s = world.time_s();
  frame_.camera.intrinsics = intrinsics_;
  frame_.camera.world_T_optical = world.frame_pose("camera_optical");
  if (!renderer_) {  // no image: the camera pose and the true corners only
    frame_.detection = perception::CornerDetection{};
    frame_.detection.px.fill(Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
    frame_.detection.reason = "not_rendered";
    frame_.measurement = perception::CornerMeasurement{};
    frame_.measurement.time_s = frame_.time_s;
    frame_.true_px = sim::true_corner_pixels(world, frame_.camera);
    ++timing_.frames;
    return frame_;
  }
  render::Scene scene = world.visual_scene();
  scene.lighting = lighting_;
  scene.light_dir = light_dir_;
  place_light(scene_spec_, frame_.camera, scene);
  renderer_->render_into(scene, frame_.camera, render::RenderOutputs::kRgb, frame_.image);
  add_noise(frame_.image.rgb, spec_.pixel_noise_std, noise_rng_);
  const auto ts = Clock::now();
  if (sensor_.spec().any()) sensor_.apply(frame_.image.rgb, exposure_shift(world, frame_.camera));
  const auto t1 = Clock::now();
  perception::RgbImageView view{frame_.image.rgb.data(), frame_.image.width, frame_.image.height, 0};
  if (undistort_) {  // perception sees the ideal pinhole image of the calibrated camera
    const cv::Mat raw(frame_.image.height, frame_.image.width, CV_8UC3, frame_.image.rgb.data());
    undistort_->apply(raw, undistorted_);
    view.data = undistorted_.data;
  }
  // the camera's attitude as the arm knows it: forward kinematics of the joint readings (kModel uses it)
  const Eigen::Matrix3d world_R_camera = arm_.base_T_camera(world.joint_positions()).linear();
  detector_.set_focus(perception::face_focus(tracker_));  // the face near where it was last seen
  frame_.detection = tracker_.update(detector_.detect(view, world_R_camera.transpose().col(2)));
  frame_.measurement.time_s = frame_.time_s;
  for (int i = 0; i < 4; ++i) {
    frame_.measurement.px[i] = frame_.detection.px[i];
    frame_.measurement.visible[i] = frame_.detection.complete && frame_.detection.visible[i];
  }
  frame_.measurement.blob = face_blob(frame_.detection);
  const auto t2 = Clock::now();
  frame_.true_px = sim::true_corner_pixels(world, frame_.camera);
  timing_.render_s += seconds(t0, t1);
  timing_.sensor_s += seconds(ts, t1);
  timing_.perception_s += seconds(t1, t2);
  timing_.truth_s += seconds(t2, Clock::now());
  ++timing_.frames;
  return frame_;
}

render::RenderResult CameraRig::overview(const sim::World& world) {
  render::Scene scene = world.visual_scene();
  scene.lighting = lighting_;
  scene.light_dir = light_dir_;
  place_light(scene_spec_, frame_.camera, scene);  // the ring light where the eye-in-hand camera last was
  if (!renderer_) throw std::logic_error("CameraRig::overview: no renderer");
  return renderer_->render(scene, overview_camera(intrinsics_), render::RenderOutputs::kRgb);
}

std::optional<double> detection_error_px(const CameraFrame& frame) {
  if (!frame.detection.complete) return std::nullopt;
  double sum = 0;
  for (int i = 0; i < 4; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& t : frame.true_px) {
      if (t) best = std::min(best, (frame.detection.px[i] - *t).norm());
    }
    if (!std::isfinite(best)) return std::nullopt;
    sum += best;
  }
  return sum / 4;
}

}  // namespace vsgrasp::runs
