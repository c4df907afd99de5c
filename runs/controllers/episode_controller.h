// The episode-controller interface: what a controller hands the episode loop each camera frame
// (ControlCommand), the interface of the closed-loop controllers (EpisodeController) and that of the one
// ground-truth baseline (GroundTruthController). Closed-loop controllers get control::ControllerInput only
// (perception output and the robot's own joint readings): no ground truth can reach them through it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "control/arm_types.h"
#include "control/controller_input.h"
#include "control/grasp_phase.h"
#include "control/servo_law.h"
#include "runs/controllers/outcome.h"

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
  /// The planned meeting with the cube (interception), world frame, with its 1-sigma uncertainty; NaN
  /// when none.
  Eigen::Vector3d meeting_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double meeting_t_s = std::numeric_limits<double>::quiet_NaN();
  double meeting_sigma_m = std::numeric_limits<double>::quiet_NaN();
};

/// What a user's controller (or servo law) throws to end the episode with outcome controller_error; the
/// message names what failed. The run goes on with the next episode.
class ControllerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What a user's controller throws to stop the whole run rather than one episode (the Python module: on
/// Ctrl-C inside a callback). The finished episodes are kept (--resume continues).
class RunInterrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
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
  /// Controllers that servo through the grasp stage (ControllerKind::servo_stage) pass every servo frame to
  /// `observer`; the others ignore it.
  virtual void set_servo_observer(control::ServoObserver observer) { (void)observer; }
};

/// What the ground-truth baseline reads each camera frame: the simulator's TRUE cube pose and velocity
/// (never given to an EpisodeController).
struct GroundTruthObservation {
  double time_s = 0;
  Eigen::Isometry3d cube_pose = Eigen::Isometry3d::Identity();  // world_T_cube, centre
  Eigen::Vector3d cube_velocity_mps = Eigen::Vector3d::Zero();
  double cube_height_m = 0.03;                          // edge length along z
  control::Vector5d q_rad = control::Vector5d::Zero();  // measured joints
  double left_force_n = 0, right_force_n = 0;           // finger-cube normal forces
};

/// The one baseline allowed to read ground truth (`--controller oracle`, docs/design.md §1): an upper bound,
/// not a controller a robot could run.
class GroundTruthController {
 public:
  virtual ~GroundTruthController() = default;
  /// One control period of `dt_s` (the camera period).
  virtual ControlCommand update(const GroundTruthObservation& truth, double dt_s) = 0;
  virtual GraspPhase phase() const = 0;
  /// Sim time at which the jaws closed on the cube (lift began); -1 before.
  virtual double grasp_time_s() const = 0;
};

}  // namespace vsgrasp::runs
