// The grasp state machine of the closed-loop controllers, driven by perception output and the arm's own
// joint readings only (docs/design.md §1). Reported phases (control::GraspPhase) and the stages inside:
//
//   kApproach  search   no full face seen yet: a face-coloured blob (cut by the image border, occluded)
//                       steers the TCP over the point its centroid's ray meets on the expected face plane;
//                       with nothing in view, a survey pose above the start band, the waist sweeping
//                       (starting toward the side a blob was last seen on)
//              coarse   face seen: position targets (top-down IK) to the pre-grasp above the cube position
//                       estimated from the back-projected face (face_back_projection.h) plus its estimated motion
//              track    IBVS (control::IbvsController) at s*(approach height) until the eq. (14) error is
//                       below align_err_px for align_frames frames in a row ("small and steady")
//   kDescend   visual   IBVS toward s*(h) with h falling at descend_speed_mps (the reference's own image
//                       velocity fed forward), down to visual_min_height_m above the face
//              blind    position targets down to the grasp height over the estimated cube position,
//                       updated by every full view and extrapolated with the estimated velocity in between
//                       (the jaws hide the face in the last centimetres)
//   kDescend   intercept (a cube estimated faster than intercept_min_speed_mps) instead of track and the
//                       visual descent: position targets over the cube's predicted position, descending at
//                       intercept_descend_speed_mps while the TCP is over it, to the meeting point at the
//                       grasp height; re-planned every frame, back to coarse (then track) when the meeting
//                       point is less certain than intercept_max_sigma_m or cannot be reached
//   kClose     jaws closing for close_time_s, following the predicted cube motion
//   kLift      TCP straight up by lift_m (IK), at lift_speed_mps
//   kHold      hold_s, then kDone.
// Failures (the episode ends): target_lost (no face for target_lost_s before the descent, or none found
// within search_timeout_s), unreachable / joint_limit (the pre-grasp or a position target has no valid
// top-down IK solution for unreachable_s, or a joint sits at its range limit while servoing).
#pragma once

#include <algorithm>
#include <deque>
#include <string>

#include "common/reach_band.h"
#include "control/arm_kinematics.h"
#include "control/controller_input.h"
#include "control/face_back_projection.h"
#include "control/grasp_phase.h"
#include "control/grasp_settings.h"
#include "control/ibvs_controller.h"
#include "control/pregrasp.h"
#include "control/servo_law.h"
#include "control/shuttle_prediction.h"
#include "control/top_down_ik.h"

namespace vsgrasp::control {

enum class GraspStageStep {
  kSearch,
  kCoarse,
  kTrack,
  kDescendVisual,
  kDescendBlind,
  kIntercept,
  kClose,
  kLift,
  kHold,
  kDone
};
std::string to_string(GraspStageStep s);

enum class GraspFailure { kNone, kTargetLost, kUnreachable, kJointLimit, kLearnerDiverged };
std::string to_string(GraspFailure f);

/// The grasp's motion (scenario grasp.*) and the thresholds (scenario controller.*) from
/// control/grasp_settings.h, then the stage's own settings.
struct GraspStageConfig : GraspMotion, StageThresholds {
  // geometry of the grasp
  double lift_speed_mps = 0.05;
  double tip_clearance_m = 0.005;   // fingertips this far above the support at the grasp
  double tcp_above_tips_m = 0.010;  // assets/rvm2: TCP 0.170 m, fingertips 0.180 m from the flange
  // thresholds
  double unreachable_s = 0.5;      // no IK solution for the pre-grasp this long: unreachable/joint_limit
  double velocity_window_s = 0.3;  // cube velocity from a line fit over this much of the face track
  // survey pose of the search: TCP radius and height, waist sweep centre, amplitude and rate (the sweep
  // covers centre +- amplitude; runs/ibvs_episode_controller.cpp sets them from the scenario's workspace)
  double search_radius_m = 0.50;
  double search_height_m = 0.32;
  double search_centre_deg = 0.0;
  double search_sweep_deg = 40.0;
  double search_sweep_degps = 60.0;
  // steering toward a partial view in the search: the face plane height assumed before the first full
  // estimate (the set-up's support height + cube height, not measured), the TCP radius band the target is
  // clamped to, and how long the last blob target is kept after the blob vanished before sweeping
  double search_face_z_m = 0.14;
  double search_min_radius_m = 0.36;
  double search_max_radius_m = 0.56;
  double search_blob_hold_s = 0.5;
  // settling: servoing fails `joint_limit` within this margin of a joint's range; the blind descent is
  // there when the TCP is within settle_tolerance_m of the grasp height and blind_xy_tolerance_m of the
  // estimated centre for blind_settle_frames frames (or after blind_max_s); the lift is done within
  // settle_tolerance_m of its height for lift_settle_frames frames
  double joint_limit_margin_deg = 0.2;
  double settle_tolerance_m = 0.002;
  double blind_xy_tolerance_m = 0.004;
  int blind_settle_frames = 3;
  double blind_max_s = 3.0;
  int lift_settle_frames = 5;
  // the band the cube's centre stays in, and whether the tray turns back at its edge (a shuttle table:
  // scenario workspace.boundary shuttle; runs/ibvs_episode_controller.cpp sets both from the scenario, a
  // property of the cell, not of this episode). With it, the estimated motion is extrapolated along the
  // estimated line and folded back at the band's edges (the blind descent follows a reversal).
  vsgrasp::ReachBand reach_band;
  bool reverses_at_reach_edge = false;
};

/// Throws std::invalid_argument naming the field.
void validate(const GraspStageConfig& c);

struct GraspStageOutput {
  GraspPhase phase = GraspPhase::kApproach;
  GraspStageStep step = GraspStageStep::kSearch;
  bool velocity_mode = false;  // value is qdot [rad/s] (IBVS) or q targets [rad]
  Vector5d value = Vector5d::Zero();
  bool close_gripper = false;
  GraspFailure failure = GraspFailure::kNone;
  std::string failure_reason;
  IbvsOutput ibvs;               // this frame's servo figures (features, s*, errors)
  bool servoing = false;         // the servo command was used this frame (track / visual descent)
  bool servo_step = false;       // the stage was in track or visual descent when the frame began
  bool from_servo_law = false;   // the command came from the ServoLaw (the learned net), not from IBVS
  bool tracking_sample = false;  // servoing after the first convergence: counts for the median
  double measured_err_px = std::numeric_limits<double>::quiet_NaN();  // eq. (14), measured corners vs s*
  // the planned meeting with the cube (interception; NaN when none): where, when, and its uncertainty (1
  // sigma of the predicted position there, m)
  Eigen::Vector3d meeting_m = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double meeting_t_s = std::numeric_limits<double>::quiet_NaN();
  double meeting_sigma_m = std::numeric_limits<double>::quiet_NaN();
};

class GraspStage {
 public:
  /// reference_features must be valid at cfg.approach_height_m (throws std::invalid_argument otherwise).
  GraspStage(const ArmKinematics& arm, const PinholeIntrinsics& intrinsics, const CubeModel& cube,
             const GraspStageConfig& config, const IbvsConfig& ibvs);

  /// Replaces the IBVS command in track and visual descent by `law` (not owned; nullptr: IBVS).
  void set_servo_law(ServoLaw* law) { servo_law_ = law; }

  /// One camera frame (perception output + joint readings only).
  GraspStageOutput update(const ControllerInput& input);

  GraspPhase phase() const { return phase_of(step_); }
  GraspStageStep step() const { return step_; }
  /// Sim time the lift began (jaws closed); -1 before.
  double grasp_time_s() const { return grasp_time_s_; }
  /// eq. (14) at the start of the descent (end of tracking); NaN before.
  double final_track_err_px() const { return final_track_err_px_; }
  const IbvsController& ibvs() const { return ibvs_; }

  static GraspPhase phase_of(GraspStageStep s);

 private:
  struct FaceSample {
    double t;
    Eigen::Vector3d centre;
  };
  /// Where and when the TCP can meet the cube at the grasp height (found = false: not within the horizon).
  struct Meeting {
    bool found = false;
    double t_s = 0;
    Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
    double sigma_m = 0;
  };
  void enter(GraspStageStep s, double t);
  void observe_face(double t, const FaceEstimate& f);
  Eigen::Vector3d predicted_centre(double t) const;
  /// True when the shuttle prediction from the last fit moves back along its line at t (a turn between).
  bool turned_since_last_view(double t) const;
  IkResult ik(const Eigen::Vector3d& tcp, const Vector5d& q) const;
  /// The camera's frame period (the servo filter's Ts), the step of the stage's per-frame motions.
  double frame_period_s() const { return std::max(1e-3, ibvs_.config().kalman.ts_s); }
  /// Search: TCP target over the partial face blob (NaN vector when the ray misses the plane).
  Eigen::Vector3d blob_target(const perception::FaceBlob& blob, const Vector5d& q) const;

  /// What one frame's stage step needs (computed once in update()).
  struct Frame {
    const ControllerInput& in;
    double t;
    Vector5d q;
    Eigen::Vector3d tcp;
    double grasp_z;         // TCP height at the grasp
    Eigen::Vector3d ahead;  // estimated cube centre lead_s ahead
    bool full_view;
    GraspStageOutput& out;
  };
  /// Fills the failure into f.out; returns true (the episode ends).
  bool fail(Frame& f, GraspFailure failure, const std::string& why);
  IkResult position(Frame& f, const Eigen::Vector3d& target);
  bool check_failures(Frame& f);
  void reapproach(Frame& f);
  void apply_servo(Frame& f, const ServoCommand& c);
  // one per stage step; true when the episode fails this frame
  bool step_search(Frame& f);
  bool step_coarse(Frame& f);
  bool step_track(Frame& f);
  bool step_descend_visual(Frame& f);
  bool step_descend_blind(Frame& f);
  bool step_intercept(Frame& f, const Meeting& m);  // m: this frame's plan_meeting
  /// Interception's xy position target: the TCP over the cube's predicted position `now` (this frame's).
  Eigen::Vector2d intercept_aim(const Frame& f, const Eigen::Vector3d& now);
  /// The meeting point: the earliest time the arm (at intercept speed) can be at the grasp pose over the
  /// cube's predicted position then; its uncertainty from the velocity fit.
  Meeting plan_meeting(const Frame& f) const;
  /// True when the estimated motion asks for interception now.
  bool wants_interception(const Frame& f) const;
  bool step_close(Frame& f);
  bool step_lift(Frame& f);
  bool step_hold(Frame& f);
  /// The servo command of a track / visual-descent frame: IBVS's, or the servo law's.
  ServoCommand servo_command(const GraspStageOutput& out, double t);

  ServoLaw* servo_law_ = nullptr;
  ArmKinematics arm_;
  TopDownIk ik_;
  PinholeIntrinsics k_;
  CubeModel cube_;
  GraspStageConfig cfg_;
  ReferenceFeatures ref_approach_;
  IbvsController ibvs_;

  GraspStageStep step_ = GraspStageStep::kSearch;
  double step_start_s_ = 0.0;
  double start_s_ = std::numeric_limits<double>::quiet_NaN();
  double grasp_time_s_ = -1.0;
  double final_track_err_px_ = std::numeric_limits<double>::quiet_NaN();
  int aligned_frames_ = 0;
  bool converged_once_ = false;
  double last_face_s_ = std::numeric_limits<double>::quiet_NaN();
  double ik_bad_since_s_ = std::numeric_limits<double>::quiet_NaN();
  // face track in the base frame
  std::deque<FaceSample> faces_;
  Eigen::Vector3d centre_m_ = Eigen::Vector3d::Zero();
  double centre_t_s_ = 0.0;
  Eigen::Vector3d velocity_mps_ = Eigen::Vector3d::Zero();
  double centre_sigma_m_ = 0.0, velocity_sigma_mps_ = 0.0;  // 1 sigma of the fit (0 before a fit)
  bool velocity_fitted_ = false;
  int fast_frames_ = 0;  // full views in a row with the speed surely above intercept_min_speed_mps
  double top_z_m_ = 0.0;
  double jaw_yaw_rad_ = 0.0;
  bool have_face_ = false;
  // descent / close / lift state
  double h_ref_m_ = 0.0;                                    // current s* height (visual descent)
  double z_cmd_m_ = 0.0;                                    // commanded TCP height (position stages)
  Eigen::Vector2d aim_offset_m_ = Eigen::Vector2d::Zero();  // interception: the integrated lag of the TCP
  bool closing_on_intercept_ = false;                       // the close began at the end of an interception
  Eigen::Vector2d hold_xy_m_ = Eigen::Vector2d::Zero();
  double lift_from_z_m_ = 0.0;
  int settled_frames_ = 0;
  // search: sweep phase phi (azimuth = A sin phi), the last blob target and when it was seen
  double search_phase_rad_ = 0.0;
  double search_last_s_ = std::numeric_limits<double>::quiet_NaN();
  bool sweeping_ = true;
  Eigen::Vector3d blob_target_m_ = Eigen::Vector3d::Zero();
  double blob_seen_s_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace vsgrasp::control
