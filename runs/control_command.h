// What a controller hands the episode runner each camera frame, and the interface of the closed-loop
// controllers. Closed-loop controllers get control::ControllerInput only (perception output and the
// robot's own joint readings): no ground truth can reach them through this interface.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "control/arm_types.h"
#include "control/controller_input.h"
#include "control/grasp_phase.h"
#include "runs/outcome.h"

namespace vsgrasp::runs {

using control::GraspPhase;

struct ControlCommand {
  enum class Mode { kPosition, kVelocity };
  Mode mode = Mode::kPosition;
  control::Vector5d value = control::Vector5d::Zero();  // q targets [rad] or qdot targets [rad/s]
  bool close_gripper = false;
  /// Set when the controller ends the episode (target lost, unreachable, learner diverged, ...).
  std::optional<EpisodeOutcome> failure;
  std::string failure_reason;
  /// Per-frame figures for the log (NaN when not applicable).
  double image_error_px = std::numeric_limits<double>::quiet_NaN();
  std::array<Eigen::Vector2d, 4> predicted_px{};  // predictor output used as the measurement
  std::array<Eigen::Vector2d, 4> reference_px{};  // s*
  bool has_features = false;
  bool servoing = false;  // the command came from the servo (track / visual descent)
};

/// A closed-loop grasping controller (IBVS, FIRL): camera-rate updates from perception only.
class EpisodeController {
 public:
  virtual ~EpisodeController() = default;
  virtual ControlCommand update(const control::ControllerInput& input) = 0;
  virtual GraspPhase phase() const = 0;
  /// Sim time at which the jaws closed on the cube (lift began); -1 before.
  virtual double grasp_time_s() const = 0;
  /// Per-episode figures for results.jsonl (image errors, frames per stage, ...); reproducible values only.
  virtual nlohmann::ordered_json metrics() const { return nlohmann::ordered_json::object(); }
};

}  // namespace vsgrasp::runs
