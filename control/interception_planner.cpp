#include "control/interception_planner.h"

#include <algorithm>

namespace vsgrasp::control {
namespace {

constexpr int kFastViewsToIntercept = 10;  // the speed estimate above the threshold this many views in a row
// the aim: the integral of the TCP's lag (per frame gain), integrated within this distance of the cube,
// bounded to this much
constexpr double kAimIntegralGain = 0.5;
constexpr double kAimIntegrateWithinM = 0.02;
constexpr double kAimOffsetMaxM = 0.01;
// the meeting point is searched at this spacing up to this far ahead
constexpr double kMeetingStepS = 0.02, kMeetingHorizonS = 3.0;

}  // namespace

bool InterceptionPlanner::wants_interception(const FaceTrack& track, bool full_view) const {
  return cfg_.enabled && track.seen() && full_view && track.fast_views() >= kFastViewsToIntercept;
}

Meeting InterceptionPlanner::plan_meeting(const FaceTrack& track, double t, const Vector5d& q,
                                          const Eigen::Vector3d& tcp, double grasp_z,
                                          const GraspIk& ik) const {
  Meeting m;
  for (double tau = kMeetingStepS; tau <= kMeetingHorizonS + 1e-9; tau += kMeetingStepS) {
    const Eigen::Vector3d c = track.predicted_centre(t + tau);
    const Eigen::Vector3d grasp(c.x(), c.y(), grasp_z);
    const IkResult r = ik(grasp);
    if (!r.ok()) continue;
    // the slowest joint at half its Table 1 speed, and the descent at its own speed
    const double joints_s =
        ((r.q_rad - q).cwiseAbs().array() / (0.5 * joint_speed_radps_.array())).maxCoeff();
    const double descent_s = std::max(0.0, tcp.z() - grasp_z) / cfg_.descend_speed_mps;
    if (std::max(joints_s, descent_s) <= tau) {
      m.found = true;
      m.t_s = t + tau;
      m.point_m = grasp;
      m.sigma_m = track.centre_sigma_m() + track.velocity_sigma_mps() * tau;
      return m;
    }
  }
  return m;
}

// the joint reference reaches each target at the end of the frame interval: aim at the cube's predicted
// position one frame ahead, plus an integral of the TCP's lag behind it (the joint motors' own lag),
// integrated once the TCP is near and bounded (no wind-up while the arm runs at its speed limits)
Eigen::Vector2d InterceptionPlanner::aim(const FaceTrack& track, double t, double dt,
                                         const Eigen::Vector2d& tcp_xy, const Eigen::Vector3d& now) {
  if ((tcp_xy - now.head<2>()).norm() < kAimIntegrateWithinM) {
    aim_offset_m_ += kAimIntegralGain * (now.head<2>() - tcp_xy);
    if (aim_offset_m_.norm() > kAimOffsetMaxM) aim_offset_m_ *= kAimOffsetMaxM / aim_offset_m_.norm();
  }
  return track.predicted_centre(t + dt).head<2>() + aim_offset_m_;
}

}  // namespace vsgrasp::control
