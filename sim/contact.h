// Contact points reported by sim::World after a step, and a small summary for judging grasps.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace vsgrasp::sim {

/// Names of the scene bodies (robot links keep their URDF names).
inline constexpr const char* kCubeName = "cube";
inline constexpr const char* kTrayName = "tray";
inline constexpr const char* kTableName = "table";
inline constexpr const char* kGroundName = "ground";
/// Clutter boxes are named clutter_0, clutter_1, ... (WorldConfig::clutter's order).
inline constexpr const char* kClutterPrefix = "clutter_";
inline std::string clutter_name(std::size_t index) { return kClutterPrefix + std::to_string(index); }
inline bool is_clutter_name(const std::string& body) { return body.rfind(kClutterPrefix, 0) == 0; }

/// One contact point of the last step (a Bullet manifold point).
struct Contact {
  std::string body_a, body_b;
  /// Normal force [N] = applied normal impulse of the last solve / dt (>= 0).
  double normal_force_n = 0;
  /// Unit contact normal on B, world frame, pointing from B toward A.
  Eigen::Vector3d normal_on_b = Eigen::Vector3d::UnitZ();
  /// Signed distance [m]: negative = penetration.
  double distance_m = 0;
  Eigen::Vector3d point_on_a_m = Eigen::Vector3d::Zero();  // world
  Eigen::Vector3d point_on_b_m = Eigen::Vector3d::Zero();  // world
  /// Friction force on A [N], world: the applied lateral impulses of the last solve / dt along the
  /// solver's friction directions (one or two rows per point, docs/design.md §5).
  Eigen::Vector3d friction_force_n = Eigen::Vector3d::Zero();
  /// The solver's first friction direction (unit, world, orthogonal to the normal).
  Eigen::Vector3d friction_dir1 = Eigen::Vector3d::UnitX();
  /// Combined friction coefficient of the pair (Bullet: the product of the two bodies' coefficients).
  double friction_coefficient = 0;
};

/// Aggregate of the contact points between two bodies that lie within max_distance_m.
struct ContactSummary {
  int points = 0;
  double normal_force_n = 0;  // sum over the points [N]
  /// Force-weighted mean normal on B (unit; the plain mean if all forces are 0; zero if no points).
  Eigen::Vector3d normal_on_b = Eigen::Vector3d::Zero();
  double min_distance_m = 0;  // most negative distance (0 if no points)
};

/// Sums the points with distance <= max_distance_m.
ContactSummary summarize(const std::vector<Contact>& contacts, double max_distance_m = 0.001);

}  // namespace vsgrasp::sim
