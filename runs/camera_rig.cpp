#include "runs/camera_rig.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "sim/ground_truth.h"

namespace vsgrasp::runs {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// 65 536 equal-probability quantiles of the standard normal: q[i] = Φ⁻¹((i + ½) / 65 536), by bisection
/// on Φ(x) = erfc(−x/√2)/2 (computed once). Indexing it with 16 uniform random bits draws N(0, 1) by
/// inverse-CDF sampling at 16-bit resolution (tails cut at ±4.3σ), the same on every standard library.
const std::array<float, 65536>& normal_quantiles() {
  static const std::array<float, 65536> table = [] {
    std::array<float, 65536> q{};
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double p = (static_cast<double>(i) + 0.5) / 65536.0;
      double lo = -9.0, hi = 9.0;
      for (int it = 0; it < 48; ++it) {
        const double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(-mid / std::numbers::sqrt2) < p ? lo : hi) = mid;
      }
      q[i] = static_cast<float>(0.5 * (lo + hi));
    }
    return q;
  }();
  return table;
}

/// Adds N(0, std_grey²) to every channel and rounds back to 8 bits; four draws per 64-bit word of `rng`.
/// ≈ 2 ns per value (a Box–Muller draw per value cost ≈ 20× the render at 640×480).
void add_noise(std::vector<std::uint8_t>& rgb, double std_grey, std::mt19937_64& rng) {
  if (std_grey <= 0) return;
  const std::array<float, 65536>& q = normal_quantiles();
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

}  // namespace

void apply_perception_colours(sim::WorldConfig& c) {
  c.cube.top_rgb = Eigen::Vector3f(0.1f, 0.8f, 0.2f);
  c.cube.rgb = Eigen::Vector3f(0.8f, 0.15f, 0.1f);
  c.tray.rgb = Eigen::Vector3f(0.35f, 0.4f, 0.6f);
  c.table.rgb = Eigen::Vector3f(0.6f, 0.55f, 0.5f);
}

CameraRig::CameraRig(render::Renderer& renderer, const CameraSpec& spec, std::uint64_t seed)
    : renderer_(renderer),
      spec_(spec),
      intrinsics_(render::Intrinsics::from_vertical_fov(spec.width, spec.height, spec.fov_y_deg * kDeg)),
      noise_rng_(seed ^ 0x6a09e667f3bcc909ULL) {
  perception::CornerDetectorOptions options;
  options.face_rgb = Eigen::Vector3f(0.1f, 0.8f, 0.2f);
  detector_ = perception::CornerDetector(options);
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
  renderer_.render_into(world.visual_scene(), frame_.camera, render::RenderOutputs::kRgb, frame_.image);
  add_noise(frame_.image.rgb, spec_.pixel_noise_std, noise_rng_);
  const auto t1 = Clock::now();
  const perception::RgbImageView view{frame_.image.rgb.data(), frame_.image.width, frame_.image.height, 0};
  frame_.detection = tracker_.update(detector_.detect(view));
  frame_.measurement.time_s = frame_.time_s;
  for (int i = 0; i < 4; ++i) {
    frame_.measurement.px[i] = frame_.detection.px[i];
    frame_.measurement.visible[i] = frame_.detection.complete && frame_.detection.visible[i];
  }
  frame_.measurement.blob = face_blob(frame_.detection);
  const auto t2 = Clock::now();
  frame_.true_px = sim::true_corner_pixels(world, frame_.camera);
  timing_.render_s += seconds(t0, t1);
  timing_.perception_s += seconds(t1, t2);
  timing_.truth_s += seconds(t2, Clock::now());
  ++timing_.frames;
  return frame_;
}

render::RenderResult CameraRig::overview(const sim::World& world) {
  return renderer_.render(world.visual_scene(), overview_camera(intrinsics_), render::RenderOutputs::kRgb);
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
