// The interception of a fast cube (docs/closed_loop.md, interception): whether the face track asks for
// it, the meeting point (the earliest time the arm can be at the grasp pose over the cube's predicted
// position then, and how certain that position is), and each frame's xy aim of the TCP (the predicted
// position one frame ahead plus a bounded integral of the TCP's lag behind it).
#pragma once

#include <Eigen/Core>
#include <functional>

#include "control/arm_types.h"
#include "control/face_track.h"
#include "control/top_down_ik.h"

namespace vsgrasp::control {

/// Where and when the TCP can meet the cube at the grasp height (found = false: not within the horizon).
struct Meeting {
  bool found = false;
  double t_s = 0;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  double sigma_m = 0;  // 1 sigma of the predicted cube position there (from the velocity fit)
};

struct InterceptionConfig {
  bool enabled = true;              // scenario controller.intercept
  double descend_speed_mps = 0.15;  // controller.intercept_descend_speed_mps
};

class InterceptionPlanner {
 public:
  /// Top-down IK of a TCP position from this frame's joints (the stage's jaw yaw and symmetry).
  using GraspIk = std::function<IkResult(const Eigen::Vector3d& tcp_m)>;

  /// joint_speed_radps: the arm's Table 1 speeds (the planner assumes half of them).
  InterceptionPlanner(const InterceptionConfig& config, const Vector5d& joint_speed_radps)
      : cfg_(config), joint_speed_radps_(joint_speed_radps) {}

  /// True when the estimated motion asks for interception now (a full view this frame).
  bool wants_interception(const FaceTrack& track, bool full_view) const;

  /// The meeting point from the arm at joints q / TCP tcp at time t, the TCP at grasp_z at the grasp.
  Meeting plan_meeting(const FaceTrack& track, double t, const Vector5d& q, const Eigen::Vector3d& tcp,
                       double grasp_z, const GraspIk& ik) const;

  /// The TCP's xy target at time t (frame period dt) over the cube's predicted position `now` (this
  /// frame's); integrates the lag of tcp_xy while the TCP is near.
  Eigen::Vector2d aim(const FaceTrack& track, double t, double dt, const Eigen::Vector2d& tcp_xy,
                      const Eigen::Vector3d& now);
  /// Clears the lag integral (a new interception).
  void reset_aim() { aim_offset_m_.setZero(); }

 private:
  InterceptionConfig cfg_;
  Vector5d joint_speed_radps_;
  Eigen::Vector2d aim_offset_m_ = Eigen::Vector2d::Zero();  // the integrated lag of the TCP
};

}  // namespace vsgrasp::control
