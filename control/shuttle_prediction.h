// Where a cube on a shuttle table will be: moving at constant speed along its line, turning back where the
// line leaves the reach band either way (scenario workspace.boundary shuttle; the band is the cell's
// prior). Used by the grasp stage's extrapolation, which the blind last centimetres follow.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "common/reach_band.h"

namespace vsgrasp::control {

/// The position `dt_s` ≥ 0 after being at `centre` with velocity `velocity` (xy, m and m/s), folded back
/// at the band's edges. An estimate up to 5 cm past an edge along the line (it lags a reversal) is taken
/// back to the edge first. Empty when no shuttle explains it: speed below 0.1 mm/s, the estimate farther
/// outside, or a stroke below 1 mm.
std::optional<Eigen::Vector2d> shuttle_position(const ReachBand& band, const Eigen::Vector2d& centre,
                                                const Eigen::Vector2d& velocity, double dt_s);

}  // namespace vsgrasp::control
