// The band of the workspace the cube's centre stays in (scenario workspace.reach_*): radius and azimuth
// limits about the robot base. Shared by the episode set-up (draws, the shuttle's end stops) and the grasp
// stage (the shuttle's reversals, a workspace prior the cell has).
#pragma once

#include <Eigen/Core>

namespace vsgrasp {

struct ReachBand {
  double min_radius_m = 0, max_radius_m = 0;  // [m] from the base's z axis
  double max_azimuth_deg = 180;               // |azimuth| limit, from +x

  bool contains(const Eigen::Vector2d& p) const;
  /// How far the line from `p` along the unit direction `d` stays inside (1 mm steps, then 30 bisections);
  /// 0 when p lies outside.
  double stroke(const Eigen::Vector2d& p, const Eigen::Vector2d& d) const;
};

}  // namespace vsgrasp
