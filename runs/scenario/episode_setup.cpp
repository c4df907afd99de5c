#include "runs/scenario/episode_setup.h"

#include <cmath>
#include <numbers>
#include <random>

#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double uniform(std::mt19937_64& rng, const Interval& range) {
  if (range.min == range.max) return range.min;
  // explicit formula: std::uniform_real_distribution is not specified bit-for-bit across libraries
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return range.min + u * (range.max - range.min);
}

}  // namespace

sim::TrayMotion tray_motion(const EpisodeSetup& s, MotionType type) {
  const Eigen::Vector2d heading(std::cos(s.heading_rad), std::sin(s.heading_rad));
  if (s.shuttle) {
    return sim::TrayMotion::shuttle(s.cube_start_xy, heading, s.speed_mps, s.shuttle_back_m,
                                    s.shuttle_forward_m);
  }
  switch (type) {
    case MotionType::kLine:
      return sim::TrayMotion::line(s.cube_start_xy, heading, s.speed_mps);
    case MotionType::kAccel:
      return sim::TrayMotion::constant_acceleration(s.cube_start_xy, heading * s.speed_mps,
                                                    heading * s.accel_mps2);
    case MotionType::kCircle: {
      const Eigen::Vector2d left(-heading.y(), heading.x());
      const Eigen::Vector2d centre = s.cube_start_xy + left * s.circle_radius_m;
      const Eigen::Vector2d from_centre = s.cube_start_xy - centre;
      return sim::TrayMotion::circle(centre, s.circle_radius_m, s.speed_mps / s.circle_radius_m,
                                     std::atan2(from_centre.y(), from_centre.x()));
    }
  }
  return sim::TrayMotion::stationary(s.cube_start_xy);
}

Eigen::Vector2d path_position(const EpisodeSetup& s, MotionType type, double t) {
  return tray_motion(s, type).position_xy(t);  // the simulator's own motion: one formula for both
}

EpisodeLight draw_episode_light(const SceneSpec& scene, std::uint64_t seed) {
  std::mt19937_64 rng(seed ^
                      0x3c6ef372fe94f82bULL);  // a stream of its own: the cube's draws stay as they were
  EpisodeLight l;
  l.elevation_rad = uniform(rng, scene.light_elevation_deg) * kDeg;
  l.azimuth_rad = uniform(rng, scene.light_azimuth_deg) * kDeg;
  l.intensity = uniform(rng, scene.light_intensity);
  return l;
}

Eigen::Vector3d EpisodeLight::direction() const {
  return -Eigen::Vector3d(std::cos(elevation_rad) * std::cos(azimuth_rad),
                          std::cos(elevation_rad) * std::sin(azimuth_rad), std::sin(elevation_rad));
}

EpisodeSetup draw_episode_setup(const Scenario& scenario, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const WorkspaceSpec& w = scenario.workspace;
  const EpisodeLight light = draw_episode_light(scenario.scene, seed);
  for (int draw = 1; draw <= 1000; ++draw) {
    EpisodeSetup s;
    s.seed = seed;
    s.draws = draw;
    s.light = light;
    const double r = uniform(rng, w.start_radius_m);
    const double azimuth = uniform(rng, w.start_azimuth_deg) * kDeg;
    s.cube_start_xy = Eigen::Vector2d(r * std::cos(azimuth), r * std::sin(azimuth));
    s.cube_yaw_rad = uniform(rng, scenario.cube.yaw_deg) * kDeg;
    s.heading_rad = uniform(rng, scenario.motion.direction_deg) * kDeg;
    s.speed_mps = uniform(rng, scenario.motion.speed_mps);
    s.accel_mps2 = scenario.motion.accel_mps2;
    s.circle_radius_m = scenario.motion.circle_radius_m;
    if (w.boundary == "shuttle") {
      const Eigen::Vector2d d(std::cos(s.heading_rad), std::sin(s.heading_rad));
      s.shuttle = true;
      s.shuttle_forward_m = reach_band(w).stroke(s.cube_start_xy, d);
      s.shuttle_back_m = reach_band(w).stroke(s.cube_start_xy, -d);
      if (s.shuttle_back_m + s.shuttle_forward_m >= 0.02) {
        s.clutter = draw_clutter(scenario, s, seed);
        return s;
      }
      continue;
    }
    bool fits = true;
    for (double t = 0; t <= w.path_check_s && fits; t += 0.1) {
      fits = reach_band(w).contains(path_position(s, scenario.motion.type, t));
    }
    if (fits) {
      s.clutter = draw_clutter(scenario, s, seed);
      return s;
    }
  }
  if (w.boundary == "shuttle")
    throw ScenarioError(
        scenario.source() +
        ": boundary shuttle: no start in 1000 draws has a stroke of 2 cm inside the reach band "
        "('workspace.reach_radius_m' x +-'workspace.reach_azimuth_deg') along its heading; "
        "widen the bands (a zero-width band has no stroke)");
  throw ScenarioError(
      scenario.source() +
      ": no cube path in 1000 draws stays inside the reach band ('workspace.reach_radius_m' x "
      "+-'workspace.reach_azimuth_deg') for 'workspace.path_check_s'; lower motion.speed_mps"
      "/motion.accel_mps2 or path_check_s, widen the bands, or use workspace.boundary shuttle "
      "(motion.type line)");
}

}  // namespace vsgrasp::runs
