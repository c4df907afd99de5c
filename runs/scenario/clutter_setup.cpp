#include "runs/scenario/clutter_setup.h"

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "runs/scenario/episode_setup.h"
#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace {

constexpr double kPi = std::numbers::pi;

// the same formula as the cube's draws (bit-for-bit across libraries), on the clutter's stream
double uniform(std::mt19937_64& rng, double lo, double hi) {
  if (lo == hi) return lo;
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return lo + u * (hi - lo);
}

std::array<Eigen::Vector2d, 4> corners(const Eigen::Vector2d& centre, const Eigen::Vector2d& size,
                                       double yaw) {
  const Eigen::Vector2d x(std::cos(yaw), std::sin(yaw)), y(-std::sin(yaw), std::cos(yaw));
  const Eigen::Vector2d hx = 0.5 * size.x() * x, hy = 0.5 * size.y() * y;
  return {centre + hx + hy, centre - hx + hy, centre - hx - hy, centre + hx - hy};
}

// the footprints' projections on axis are disjoint
bool separated_along(const std::array<Eigen::Vector2d, 4>& a, const std::array<Eigen::Vector2d, 4>& b,
                     const Eigen::Vector2d& axis) {
  double a_lo = 1e300, a_hi = -1e300, b_lo = 1e300, b_hi = -1e300;
  for (const auto& p : a) {
    a_lo = std::min(a_lo, p.dot(axis));
    a_hi = std::max(a_hi, p.dot(axis));
  }
  for (const auto& p : b) {
    b_lo = std::min(b_lo, p.dot(axis));
    b_hi = std::max(b_hi, p.dot(axis));
  }
  return a_hi < b_lo || b_hi < a_lo;
}

bool inside_table(const Eigen::Vector2d& centre, const Eigen::Vector2d& size, double yaw) {
  const Eigen::Vector2d lo =
      kTableCentreXyM - 0.5 * kTableSizeXyM + Eigen::Vector2d::Constant(kClutterClearanceM);
  const Eigen::Vector2d hi =
      kTableCentreXyM + 0.5 * kTableSizeXyM - Eigen::Vector2d::Constant(kClutterClearanceM);
  for (const auto& p : corners(centre, size, yaw))
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) return false;
  return true;
}

}  // namespace

Eigen::Vector2d ClutterBoxSetup::position_xy(double t_s) const {
  return start_xy + speed_mps * t_s * Eigen::Vector2d(std::cos(heading_rad), std::sin(heading_rad));
}

bool rectangles_overlap(const Eigen::Vector2d& centre_a, const Eigen::Vector2d& size_a, double yaw_a,
                        const Eigen::Vector2d& centre_b, const Eigen::Vector2d& size_b, double yaw_b) {
  const auto a = corners(centre_a, size_a, yaw_a), b = corners(centre_b, size_b, yaw_b);
  for (const double yaw : {yaw_a, yaw_b}) {
    const Eigen::Vector2d x(std::cos(yaw), std::sin(yaw)), y(-std::sin(yaw), std::cos(yaw));
    if (separated_along(a, b, x) || separated_along(a, b, y)) return false;
  }
  return true;
}

std::vector<ClutterBoxSetup> draw_clutter(const Scenario& scenario, const EpisodeSetup& cube_setup,
                                          std::uint64_t seed) {
  const ClutterSpec& c = scenario.clutter;
  std::vector<ClutterBoxSetup> boxes;
  if (c.boxes <= 0) return boxes;
  std::mt19937_64 rng(seed ^
                      0x510e527fade682d1ULL);  // a stream of its own: the cube's draws stay as they were
  const Eigen::Vector2d size(c.size_m[0], c.size_m[1]);
  const Eigen::Vector2d padded = size + Eigen::Vector2d::Constant(2 * kClutterClearanceM);
  const double check_s = scenario.workspace.path_check_s;
  const auto fits = [&](const ClutterBoxSetup& b) {
    for (double t = 0; t <= check_s + 1e-9; t += 0.1) {
      const Eigen::Vector2d p = b.position_xy(t);
      if (!inside_table(p, size, b.yaw_rad)) return false;
      const Eigen::Vector2d tray = path_position(cube_setup, scenario.motion.type, t);
      if (rectangles_overlap(p, padded, b.yaw_rad, tray, kTraySizeXyM, 0.0)) return false;
      for (const ClutterBoxSetup& o : boxes)
        if (rectangles_overlap(p, padded, b.yaw_rad, o.position_xy(t), size, o.yaw_rad)) return false;
    }
    return true;
  };
  for (int i = 0; i < c.boxes; ++i) {
    bool placed = false;
    for (int draw = 0; draw < 1000 && !placed; ++draw) {
      ClutterBoxSetup b;
      const double d = uniform(rng, c.distance_m.min, c.distance_m.max);
      const double bearing = uniform(rng, -kPi, kPi);
      b.start_xy = cube_setup.cube_start_xy + d * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
      b.yaw_rad = uniform(rng, -0.25 * kPi, 0.25 * kPi);
      b.heading_rad = uniform(rng, -kPi, kPi);
      const double speed = uniform(rng, c.speed_mps.min, c.speed_mps.max);
      b.speed_mps = c.motion == "line" ? speed : 0.0;
      if (fits(b)) {
        boxes.push_back(b);
        placed = true;
      }
    }
    if (!placed) {
      std::ostringstream msg;
      msg << scenario.source() << ": key 'clutter.distance_m' {min: " << c.distance_m.min
          << ", max: " << c.distance_m.max << "}: no place in 1000 draws for clutter box " << i + 1 << " of "
          << c.boxes << " keeps " << kClutterClearanceM * 1e3
          << " mm off the tray (0.30 x 0.30 m around the cube), off the other boxes and on the table for "
             "'workspace.path_check_s' ("
          << check_s
          << " s): raise the distance (the tray's corner is 0.21 m from the cube's start), or lower "
             "clutter.boxes, clutter.size_m or clutter.speed_mps";
      throw ScenarioError(msg.str());
    }
  }
  return boxes;
}

}  // namespace vsgrasp::runs
