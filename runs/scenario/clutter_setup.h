// Per-episode draws of the clutter boxes (clutter.*): where each box starts, its yaw and, for
// clutter.motion line, its heading and speed. From the episode seed on a random stream of their own, after
// the cube's draws and apart from them: the cube's start, yaw, heading and speed do not depend on the
// clutter keys.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {

struct EpisodeSetup;

/// The table of every episode (world frame): its top's centre and size in xy [m]; large enough for every
/// path the workspace bands allow.
inline const Eigen::Vector2d kTableCentreXyM{0.42, 0.0};
inline const Eigen::Vector2d kTableSizeXyM{0.54, 1.2};
/// The tray's footprint [m] (sim::TrayConfig's default), centred on the cube's start and moving with it.
inline const Eigen::Vector2d kTraySizeXyM{0.30, 0.30};
/// The clearance a clutter box keeps from the tray, the other boxes and the table's edge [m].
inline constexpr double kClutterClearanceM = 0.005;

/// One clutter box of an episode.
struct ClutterBoxSetup {
  Eigen::Vector2d start_xy = Eigen::Vector2d::Zero();  // centre at t = 0
  double yaw_rad = 0;
  double heading_rad = 0;  // clutter.motion line: the direction of travel in world xy
  double speed_mps = 0;    // 0 for static boxes
  /// The centre at time t (a straight line at speed_mps; static boxes stay where they are).
  Eigen::Vector2d position_xy(double t_s) const;
};

/// Draws clutter.boxes boxes for a setup whose cube draws are done: distance from the cube's start in
/// clutter.distance_m, bearing and yaw uniform, heading uniform and speed in clutter.speed_mps (motion
/// line). A draw is redrawn while its footprint (plus kClutterClearanceM) touches the tray's or an
/// earlier box's, or leaves the table, at any tenth of a second up to workspace.path_check_s. Throws
/// ScenarioError naming clutter.distance_m when no draw in 1000 fits.
std::vector<ClutterBoxSetup> draw_clutter(const Scenario& scenario, const EpisodeSetup& cube_setup,
                                          std::uint64_t seed);

/// Whether two rectangles in the plane (centre, full size, yaw) overlap (separating axes).
bool rectangles_overlap(const Eigen::Vector2d& centre_a, const Eigen::Vector2d& size_a, double yaw_a,
                        const Eigen::Vector2d& centre_b, const Eigen::Vector2d& size_b, double yaw_b);

}  // namespace vsgrasp::runs
