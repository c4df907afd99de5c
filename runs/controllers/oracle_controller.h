// The "oracle": an upper-bound baseline that reads the cube's TRUE pose and velocity from the simulator
// (docs/design.md §1 allows this for one clearly named baseline only). It brings the TCP above the
// moving cube by inverse kinematics, descends while tracking it, closes, lifts and holds.
#pragma once

#include <Eigen/Geometry>
#include <string>

#include "control/arm_kinematics.h"
#include "control/grasp_phase.h"
#include "control/top_down_ik.h"
#include "runs/controllers/episode_controller.h"
#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {

using control::GraspPhase;

/// Ground truth the oracle reads (never given to the closed-loop controllers).
using OracleObservation = GroundTruthObservation;

struct OracleCommand {
  control::Vector5d q_target_rad = control::Vector5d::Zero();
  bool close_gripper = false;
  bool ik_failed = false;
  std::string ik_message;
};

class OracleController {
 public:
  OracleController(const control::ArmKinematics& arm, const GraspSpec& grasp);

  /// One control period: updates the phase and returns the joint targets. Call at the camera rate.
  OracleCommand update(const OracleObservation& obs, double dt_s);

  GraspPhase phase() const { return phase_; }
  /// Sim time at which the jaws closed on the cube (lift began); -1 before.
  double grasp_time_s() const { return grasp_time_s_; }
  /// Time the current phase began.
  double phase_start_s() const { return phase_start_s_; }

  static constexpr double kLead_s = 0.08;             // look-ahead on the cube's motion (servo lag)
  static constexpr double kTipClearance_m = 0.005;    // fingertips this far above the tray at the grasp
  static constexpr double kTcpAboveTips_m = 0.010;    // rvm2.urdf: tcp at 0.170 m, fingertips at 0.180 m
  static constexpr double kAlignTolerance_m = 0.003;  // TCP within this of the target to move on
  static constexpr double kLiftSpeed_mps = kGraspLiftSpeedMps;

 private:
  /// What one frame's targets are computed from: the time, the true cube, the TCP, the two heights.
  struct Sight {
    double t = 0;
    Eigen::Vector3d cube, tcp;
    Eigen::Vector2d cube_xy_ahead;  // the cube kLead_s ahead
    double grasp_z = 0, approach_z = 0;
  };
  void enter(GraspPhase phase, double t);
  // each phase's TCP target on this frame; each may move on to the next phase
  Eigen::Vector3d approach(const Sight& s);
  Eigen::Vector3d descend(const Sight& s, const OracleObservation& obs, double dt_s);
  Eigen::Vector3d close(const Sight& s, const OracleObservation& obs);
  Eigen::Vector3d lift(const Sight& s, double dt_s);
  Eigen::Vector3d hold(const Sight& s);

  const control::ArmKinematics& arm_;
  control::TopDownIk ik_;
  GraspSpec grasp_;
  GraspPhase phase_ = GraspPhase::kApproach;
  double phase_start_s_ = 0;
  double grasp_time_s_ = -1;
  double z_cmd_m_ = 0;                                   // commanded TCP height
  Eigen::Vector2d xy_hold_m_ = Eigen::Vector2d::Zero();  // where the lift happens
  double lift_from_z_m_ = 0;
  Eigen::Vector2d close_xy_m_ = Eigen::Vector2d::Zero();          // TCP target when the jaws start closing
  Eigen::Vector2d close_velocity_mps_ = Eigen::Vector2d::Zero();  // and the cube's velocity then
  double jaw_yaw_rad_ = 0;
  int settled_frames_ = 0;
};

}  // namespace vsgrasp::runs
