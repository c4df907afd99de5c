// The search for the cube before the first full view (docs/closed_loop.md, search): a face-coloured blob
// (cut by the image border, occluded) steers the TCP to the pre-grasp over the point its centroid's ray
// meets on the expected face plane; with nothing in view, a survey pose above the start band with the
// waist sweeping centre +- amplitude (starting toward the side the view does not cover, after a blob from
// the blob's azimuth on toward its side).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>

#include "common/pinhole_camera.h"
#include "control/arm_kinematics.h"
#include "control/top_down_ik.h"
#include "perception/corner_measurement.h"

namespace vsgrasp::control {

struct SearchSweepConfig {
  // survey pose: TCP radius and height, waist sweep centre, amplitude and peak rate
  double radius_m = 0.50;
  double height_m = 0.32;
  double centre_deg = 0.0;
  double sweep_deg = 40.0;
  double sweep_degps = 60.0;
  // a partial view: the face plane height before the first full view, the TCP radius band the target is
  // clamped to, how long the last blob target is kept after the blob vanished, and the TCP's height above
  // the face there (the pre-grasp's)
  double face_z_m = 0.14;
  double min_radius_m = 0.36;
  double max_radius_m = 0.56;
  double blob_hold_s = 0.5;
  double approach_height_m = 0.10;
};

class SearchSweep {
 public:
  /// Top-down IK of a TCP position with the jaws at a yaw, from this frame's joints.
  using YawIk = std::function<IkResult(const Eigen::Vector3d& tcp_m, double jaw_yaw_rad)>;
  /// One frame's TCP target, the jaw yaw, and the target's IK (not ok: the survey pose has none).
  struct Target {
    Eigen::Vector3d tcp_m = Eigen::Vector3d::Zero();
    double jaw_yaw_rad = 0.0;
    IkResult ik;
  };

  SearchSweep(const ArmKinematics& arm, const PinholeIntrinsics& intrinsics, const SearchSweepConfig& config)
      : arm_(arm), k_(intrinsics), cfg_(config) {}

  /// Starts over at the next frame (a new search).
  void restart();

  /// One search frame at time t from joints q. face_z_m: the face plane's height from a full view, none
  /// before one; jaw_yaw_rad: the current jaw yaw (for the check that a blob target is reachable).
  Target frame(double t, const Vector5d& q, const perception::FaceBlob& blob, std::optional<double> face_z_m,
               double jaw_yaw_rad, const YawIk& ik);

  /// The TCP target over the partial face blob (NaN vector when the ray misses the plane).
  Eigen::Vector3d blob_target(const perception::FaceBlob& blob, const Vector5d& q, double face_z_m) const;

 private:
  double advance(double t, const Vector5d& q);
  Target survey(double dt, const YawIk& ik);

  ArmKinematics arm_;
  PinholeIntrinsics k_;
  SearchSweepConfig cfg_;
  // the sweep's position in its cycle (azimuth = centre + A sin of it), the last frame's time, the last
  // blob target and when it was seen
  double cycle_rad_ = 0.0;
  double last_s_ = std::numeric_limits<double>::quiet_NaN();
  bool sweeping_ = true;
  Eigen::Vector3d blob_target_m_ = Eigen::Vector3d::Zero();
  double blob_seen_s_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace vsgrasp::control
