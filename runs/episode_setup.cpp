#include "runs/episode_setup.h"

#include <cmath>
#include <numbers>
#include <random>

#include "runs/scenario_error.h"

namespace vsgrasp::runs {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double uniform(std::mt19937_64& rng, const Interval& range) {
  if (range.min == range.max) return range.min;
  // explicit formula: std::uniform_real_distribution is not specified bit-for-bit across libraries
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return range.min + u * (range.max - range.min);
}

bool inside_reach(const WorkspaceSpec& w, const Eigen::Vector2d& p) {
  const double r = p.norm();
  const double azimuth_deg = std::atan2(p.y(), p.x()) / kDeg;
  return r >= w.reach_radius_m.min && r <= w.reach_radius_m.max &&
         std::abs(azimuth_deg) <= w.reach_azimuth_deg;
}

}  // namespace

Eigen::Vector2d path_position(const EpisodeSetup& s, MotionType type, double t) {
  const Eigen::Vector2d heading(std::cos(s.heading_rad), std::sin(s.heading_rad));
  switch (type) {
    case MotionType::kLine:
      return s.cube_start_xy + heading * s.speed_mps * t;
    case MotionType::kAccel:
      return s.cube_start_xy + heading * (s.speed_mps * t + 0.5 * s.accel_mps2 * t * t);
    case MotionType::kCircle: {
      // centre to the left of the initial tangent; counter-clockwise
      const Eigen::Vector2d left(-heading.y(), heading.x());
      const Eigen::Vector2d centre = s.cube_start_xy + left * s.circle_radius_m;
      const double phi = s.speed_mps * t / s.circle_radius_m;
      const Eigen::Vector2d from_centre = -left * s.circle_radius_m;
      const Eigen::Vector2d rotated(std::cos(phi) * from_centre.x() - std::sin(phi) * from_centre.y(),
                                    std::sin(phi) * from_centre.x() + std::cos(phi) * from_centre.y());
      return centre + rotated;
    }
  }
  return s.cube_start_xy;
}

EpisodeSetup draw_episode_setup(const Scenario& scenario, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const WorkspaceSpec& w = scenario.workspace;
  for (int draw = 1; draw <= 1000; ++draw) {
    EpisodeSetup s;
    s.seed = seed;
    s.draws = draw;
    const double r = uniform(rng, w.start_radius_m);
    const double azimuth = uniform(rng, w.start_azimuth_deg) * kDeg;
    s.cube_start_xy = Eigen::Vector2d(r * std::cos(azimuth), r * std::sin(azimuth));
    s.cube_yaw_rad = uniform(rng, scenario.cube.yaw_deg) * kDeg;
    s.heading_rad = uniform(rng, scenario.motion.direction_deg) * kDeg;
    s.speed_mps = uniform(rng, scenario.motion.speed_mps);
    s.accel_mps2 = scenario.motion.accel_mps2;
    s.circle_radius_m = scenario.motion.circle_radius_m;
    bool fits = true;
    for (double t = 0; t <= w.path_check_s && fits; t += 0.1) {
      fits = inside_reach(w, path_position(s, scenario.motion.type, t));
    }
    if (fits) return s;
  }
  throw ScenarioError((scenario.file.empty() ? std::string("scenario") : scenario.file) +
                      ": no cube path in 1000 draws stays inside 'workspace.reach_radius_m' for "
                      "'workspace.path_check_s'; lower the speed or path_check_s, or widen the bands");
}

}  // namespace vsgrasp::runs
