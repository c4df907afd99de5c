#include "runs/controllers/oracle_controller.h"

#include <algorithm>
#include <cmath>

namespace vsgrasp::runs {

OracleController::OracleController(const control::ArmKinematics& arm, const GraspSpec& grasp)
    : arm_(arm), ik_(arm), grasp_(grasp) {}

void OracleController::enter(GraspPhase phase, double t) {
  phase_ = phase;
  phase_start_s_ = t;
  settled_frames_ = 0;
}

Eigen::Vector3d OracleController::approach(const Sight& s) {
  const Eigen::Vector3d target(s.cube_xy_ahead.x(), s.cube_xy_ahead.y(), s.approach_z);
  const double err = (s.tcp - Eigen::Vector3d(s.cube.x(), s.cube.y(), s.approach_z)).norm();
  settled_frames_ = err < kAlignTolerance_m ? settled_frames_ + 1 : 0;
  if (settled_frames_ >= 5) {
    z_cmd_m_ = s.approach_z;
    enter(GraspPhase::kDescend, s.t);
  }
  return target;
}

Eigen::Vector3d OracleController::descend(const Sight& s, const OracleObservation& obs, double dt_s) {
  z_cmd_m_ = std::max(s.grasp_z, z_cmd_m_ - grasp_.descend_speed_mps * dt_s);
  const Eigen::Vector3d target(s.cube_xy_ahead.x(), s.cube_xy_ahead.y(), z_cmd_m_);
  const double err = (s.tcp - Eigen::Vector3d(s.cube.x(), s.cube.y(), s.grasp_z)).norm();
  settled_frames_ = (z_cmd_m_ == s.grasp_z && err < kAlignTolerance_m) ? settled_frames_ + 1 : 0;
  if (settled_frames_ >= 3) {
    // while the jaws close, follow the tray's motion, not the cube: the pinch itself moves the cube
    close_xy_m_ = s.cube_xy_ahead;
    close_velocity_mps_ = obs.cube_velocity_mps.head<2>();
    enter(GraspPhase::kClose, s.t);
  }
  return target;
}

Eigen::Vector3d OracleController::close(const Sight& s, const OracleObservation& obs) {
  const Eigen::Vector2d xy = close_xy_m_ + (s.t - phase_start_s_) * close_velocity_mps_;
  const Eigen::Vector3d target(xy.x(), xy.y(), z_cmd_m_);
  const bool pinched = obs.left_force_n > 1.0 && obs.right_force_n > 1.0;
  settled_frames_ = pinched ? settled_frames_ + 1 : 0;
  if (settled_frames_ >= 10 || s.t - phase_start_s_ > grasp_.close_time_s) {
    grasp_time_s_ = s.t;
    xy_hold_m_ = s.tcp.head<2>();
    lift_from_z_m_ = s.tcp.z();
    z_cmd_m_ = s.tcp.z();
    enter(GraspPhase::kLift, s.t);
  }
  return target;
}

Eigen::Vector3d OracleController::lift(const Sight& s, double dt_s) {
  z_cmd_m_ = std::min(lift_from_z_m_ + grasp_.lift_m, z_cmd_m_ + kLiftSpeed_mps * dt_s);
  const Eigen::Vector3d target(xy_hold_m_.x(), xy_hold_m_.y(), z_cmd_m_);
  const bool up = std::abs(s.tcp.z() - (lift_from_z_m_ + grasp_.lift_m)) < 0.002;
  settled_frames_ = up ? settled_frames_ + 1 : 0;
  if (settled_frames_ >= 5) enter(GraspPhase::kHold, s.t);
  return target;
}

Eigen::Vector3d OracleController::hold(const Sight& s) {
  const Eigen::Vector3d target(xy_hold_m_.x(), xy_hold_m_.y(), lift_from_z_m_ + grasp_.lift_m);
  if (phase_ == GraspPhase::kHold && s.t - phase_start_s_ >= grasp_.hold_s) enter(GraspPhase::kDone, s.t);
  return target;
}

OracleCommand OracleController::update(const OracleObservation& obs, double dt_s) {
  Sight s;
  s.t = obs.time_s;
  s.cube = obs.cube_pose.translation();
  const double half_height = 0.5 * obs.cube_height_m;
  // the TCP sits 10 mm above the fingertips: at the grasp the tips clear the tray by kTipClearance_m
  const double tray_top = s.cube.z() - half_height;
  s.grasp_z = tray_top + kTipClearance_m + kTcpAboveTips_m;
  s.approach_z = s.cube.z() + half_height + grasp_.approach_height_m;
  s.cube_xy_ahead = s.cube.head<2>() + kLead_s * obs.cube_velocity_mps.head<2>();
  s.tcp = arm_.base_T_tcp(obs.q_rad).translation();

  // jaws perpendicular to the cube's x faces: the jaw direction follows the cube's x axis (mod 90 deg)
  const Eigen::Vector3d cube_x = obs.cube_pose.linear().col(0);
  if (phase_ == GraspPhase::kApproach || phase_ == GraspPhase::kDescend) {
    jaw_yaw_rad_ = std::atan2(cube_x.y(), cube_x.x());
  }

  Eigen::Vector3d target;
  const bool closing = phase_ != GraspPhase::kApproach && phase_ != GraspPhase::kDescend;
  switch (phase_) {
    case GraspPhase::kApproach:
      target = approach(s);
      break;
    case GraspPhase::kDescend:
      target = descend(s, obs, dt_s);
      break;
    case GraspPhase::kClose:
      target = close(s, obs);
      break;
    case GraspPhase::kLift:
      target = lift(s, dt_s);
      break;
    case GraspPhase::kHold:
    case GraspPhase::kDone:
      target = hold(s);
      break;
  }

  OracleCommand cmd;
  cmd.close_gripper = closing;
  const control::IkResult ik = ik_.solve(target, jaw_yaw_rad_, obs.q_rad(4));
  cmd.ik_failed = !ik.ok();
  cmd.ik_message = ik.message;
  cmd.q_target_rad = ik.ok() ? ik.q_rad : obs.q_rad;
  return cmd;
}

}  // namespace vsgrasp::runs
