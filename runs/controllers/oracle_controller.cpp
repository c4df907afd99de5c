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

OracleCommand OracleController::update(const OracleObservation& obs, double dt_s) {
  const double t = obs.time_s;
  const Eigen::Vector3d cube = obs.cube_pose.translation();
  const double half_height = 0.5 * obs.cube_height_m;
  // the TCP sits 10 mm above the fingertips: at the grasp the tips clear the tray by kTipClearance_m
  const double tray_top = cube.z() - half_height;
  const double grasp_z = tray_top + kTipClearance_m + kTcpAboveTips_m;
  const double approach_z = cube.z() + half_height + grasp_.approach_height_m;
  const Eigen::Vector2d cube_xy_ahead = cube.head<2>() + kLead_s * obs.cube_velocity_mps.head<2>();
  const Eigen::Vector3d tcp = arm_.base_T_tcp(obs.q_rad).translation();

  // jaws perpendicular to the cube's x faces: the jaw direction follows the cube's x axis (mod 90 deg)
  const Eigen::Vector3d cube_x = obs.cube_pose.linear().col(0);
  if (phase_ == GraspPhase::kApproach || phase_ == GraspPhase::kDescend) {
    jaw_yaw_rad_ = std::atan2(cube_x.y(), cube_x.x());
  }

  Eigen::Vector3d target;
  bool close = false;
  switch (phase_) {
    case GraspPhase::kApproach: {
      target = Eigen::Vector3d(cube_xy_ahead.x(), cube_xy_ahead.y(), approach_z);
      const double err = (tcp - Eigen::Vector3d(cube.x(), cube.y(), approach_z)).norm();
      settled_frames_ = err < kAlignTolerance_m ? settled_frames_ + 1 : 0;
      if (settled_frames_ >= 5) {
        z_cmd_m_ = approach_z;
        enter(GraspPhase::kDescend, t);
      }
      break;
    }
    case GraspPhase::kDescend: {
      z_cmd_m_ = std::max(grasp_z, z_cmd_m_ - grasp_.descend_speed_mps * dt_s);
      target = Eigen::Vector3d(cube_xy_ahead.x(), cube_xy_ahead.y(), z_cmd_m_);
      const double err = (tcp - Eigen::Vector3d(cube.x(), cube.y(), grasp_z)).norm();
      settled_frames_ = (z_cmd_m_ == grasp_z && err < kAlignTolerance_m) ? settled_frames_ + 1 : 0;
      if (settled_frames_ >= 3) {
        // while the jaws close, follow the tray's motion, not the cube: the pinch itself moves the cube
        close_xy_m_ = cube_xy_ahead;
        close_velocity_mps_ = obs.cube_velocity_mps.head<2>();
        enter(GraspPhase::kClose, t);
      }
      break;
    }
    case GraspPhase::kClose: {
      close = true;
      const Eigen::Vector2d xy = close_xy_m_ + (t - phase_start_s_) * close_velocity_mps_;
      target = Eigen::Vector3d(xy.x(), xy.y(), z_cmd_m_);
      const bool pinched = obs.left_force_n > 1.0 && obs.right_force_n > 1.0;
      settled_frames_ = pinched ? settled_frames_ + 1 : 0;
      if (settled_frames_ >= 10 || t - phase_start_s_ > grasp_.close_time_s) {
        grasp_time_s_ = t;
        xy_hold_m_ = tcp.head<2>();
        lift_from_z_m_ = tcp.z();
        z_cmd_m_ = tcp.z();
        enter(GraspPhase::kLift, t);
      }
      break;
    }
    case GraspPhase::kLift: {
      close = true;
      z_cmd_m_ = std::min(lift_from_z_m_ + grasp_.lift_m, z_cmd_m_ + kLiftSpeed_mps * dt_s);
      target = Eigen::Vector3d(xy_hold_m_.x(), xy_hold_m_.y(), z_cmd_m_);
      const bool up = std::abs(tcp.z() - (lift_from_z_m_ + grasp_.lift_m)) < 0.002;
      settled_frames_ = up ? settled_frames_ + 1 : 0;
      if (settled_frames_ >= 5) enter(GraspPhase::kHold, t);
      break;
    }
    case GraspPhase::kHold:
    case GraspPhase::kDone: {
      close = true;
      target = Eigen::Vector3d(xy_hold_m_.x(), xy_hold_m_.y(), lift_from_z_m_ + grasp_.lift_m);
      if (phase_ == GraspPhase::kHold && t - phase_start_s_ >= grasp_.hold_s) enter(GraspPhase::kDone, t);
      break;
    }
  }

  OracleCommand cmd;
  cmd.close_gripper = close;
  const control::IkResult ik = ik_.solve(target, jaw_yaw_rad_, obs.q_rad(4));
  cmd.ik_failed = !ik.ok();
  cmd.ik_message = ik.message;
  cmd.q_target_rad = ik.ok() ? ik.q_rad : obs.q_rad;
  return cmd;
}

}  // namespace vsgrasp::runs
