// The grasp state machine of the closed-loop controllers, driven by perception output and the arm's own
// joint readings only (docs/design.md §1). Reported phases (control::GraspPhase) and the manoeuvres inside:
//
//   kApproach  search   no full face seen yet: a face-coloured blob (cut by the image border, occluded)
//                       steers the TCP over the point its centroid's ray meets on the expected face plane;
//                       with nothing in view, a survey pose above the start band, the waist sweeping
//                       (starting toward the side a blob was last seen on; search_sweep.h)
//              coarse   face seen: position targets (top-down IK) to the pre-grasp above the cube position
//                       estimated from the back-projected face (face_back_projection.h) plus its estimated
//                       motion (the face track, face_track.h)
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
//                       grasp height (interception_planner.h); re-planned every frame, back to coarse (then
//                       track) when the meeting point is less certain than intercept_max_sigma_m or cannot
//                       be reached
//   kClose     jaws closing for close_time_s, following the predicted cube motion
//   kLift      TCP straight up by lift_m (IK), at lift_speed_mps
//   kHold      hold_s, then kDone.
// Failures (the episode ends): target_lost (no face for target_lost_s before the descent, or none found
// within search_timeout_s), unreachable / joint_limit (the pre-grasp or a position target has no valid
// top-down IK solution for unreachable_s, or a joint sits at its range limit while servoing).
#pragma once

#include <algorithm>
#include <string>

#include "common/enum_names.h"
#include "common/reach_band.h"
#include "control/arm_kinematics.h"
#include "control/controller_input.h"
#include "control/face_back_projection.h"
#include "control/face_track.h"
#include "control/grasp_phase.h"
#include "control/grasp_settings.h"
#include "control/ibvs_controller.h"
#include "control/interception_planner.h"
#include "control/pregrasp.h"
#include "control/search_sweep.h"
#include "control/servo_law.h"
#include "control/top_down_ik.h"

namespace vsgrasp::control {

/// What the stage does within its phase (the table above); reported per frame.
enum class GraspManoeuvre {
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
inline constexpr EnumNames<GraspManoeuvre, 10> kGraspManoeuvreNames{
    "grasp manoeuvre",
    {{{GraspManoeuvre::kSearch, "search"},
      {GraspManoeuvre::kCoarse, "coarse"},
      {GraspManoeuvre::kTrack, "track"},
      {GraspManoeuvre::kDescendVisual, "descend_visual"},
      {GraspManoeuvre::kDescendBlind, "descend_blind"},
      {GraspManoeuvre::kIntercept, "intercept"},
      {GraspManoeuvre::kClose, "close"},
      {GraspManoeuvre::kLift, "lift"},
      {GraspManoeuvre::kHold, "hold"},
      {GraspManoeuvre::kDone, "done"}}}};
std::string to_string(GraspManoeuvre s);

enum class GraspFailure { kNone, kTargetLost, kUnreachable, kJointLimit, kLearnerDiverged };
inline constexpr EnumNames<GraspFailure, 5> kGraspFailureNames{
    "grasp failure",
    {{{GraspFailure::kNone, "none"},
      {GraspFailure::kTargetLost, "target_lost"},
      {GraspFailure::kUnreachable, "unreachable"},
      {GraspFailure::kJointLimit, "joint_limit"},
      {GraspFailure::kLearnerDiverged, "learner_diverged"}}}};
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
  // covers centre +- amplitude; runs/controllers/ibvs_episode_controller.cpp sets them from the scenario's
  // workspace)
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
  // scenario workspace.boundary shuttle; runs/controllers/ibvs_episode_controller.cpp sets both from the
  // scenario, a property of the cell, not of this episode). With it, the estimated motion is extrapolated
  // along the estimated line and folded back at the band's edges (the blind descent follows a reversal).
  vsgrasp::ReachBand reach_band;
  bool reverses_at_reach_edge = false;
};

/// Throws std::invalid_argument naming the field.
void validate(const GraspStageConfig& c);

struct GraspStageOutput {
  GraspPhase phase = GraspPhase::kApproach;
  GraspManoeuvre manoeuvre = GraspManoeuvre::kSearch;
  bool velocity_mode = false;  // value is qdot [rad/s] (IBVS) or q targets [rad]
  Vector5d value = Vector5d::Zero();
  bool close_gripper = false;
  GraspFailure failure = GraspFailure::kNone;
  std::string failure_reason;
  IbvsOutput ibvs;               // this frame's servo figures (features, s*, errors)
  bool servoing = false;         // the servo command was used this frame (track / visual descent)
  bool servo_frame = false;      // the stage was in track or visual descent when the frame began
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
  /// Called on every servo frame with its figures and command (empty: none).
  void set_servo_observer(ServoObserver observer) { servo_observer_ = std::move(observer); }

  /// One camera frame (perception output + joint readings only).
  GraspStageOutput update(const ControllerInput& input);

  GraspPhase phase() const { return phase_of(manoeuvre_); }
  GraspManoeuvre manoeuvre() const { return manoeuvre_; }
  /// Sim time the lift began (jaws closed); -1 before.
  double grasp_time_s() const { return grasp_time_s_; }
  /// eq. (14) at the start of the descent (end of tracking); NaN before.
  double final_track_err_px() const { return final_track_err_px_; }
  const IbvsController& ibvs() const { return ibvs_; }

  static GraspPhase phase_of(GraspManoeuvre s);

 private:
  /// What one camera frame's manoeuvre needs (computed once in update()).
  struct CameraTick {
    const ControllerInput& in;
    double t;
    Vector5d q;
    Eigen::Vector3d tcp;
    double grasp_z;         // TCP height at the grasp
    Eigen::Vector3d ahead;  // estimated cube centre lead_s ahead
    bool full_view;
    GraspStageOutput& out;
  };
  void enter(GraspManoeuvre s, double t);
  /// Takes this frame's measured corners into the face track (a full view before the close).
  void observe(const ControllerInput& in, bool full_view);
  IkResult ik(const Eigen::Vector3d& tcp, const Vector5d& q) const { return ik(tcp, q, jaw_yaw_rad_); }
  IkResult ik(const Eigen::Vector3d& tcp, const Vector5d& q, double jaw_yaw_rad) const;
  /// The camera's frame period (the servo filter's Ts), the interval of the stage's per-frame motions.
  double frame_period_s() const { return std::max(1e-3, ibvs_.config().kalman.ts_s); }

  /// Fills the failure into tick.out; returns true (the episode ends).
  bool fail(CameraTick& tick, GraspFailure failure, const std::string& why);
  IkResult position(CameraTick& tick, const Eigen::Vector3d& target);
  void apply_position(CameraTick& tick, const IkResult& r);
  bool check_failures(CameraTick& tick);
  void reapproach(CameraTick& tick);
  void apply_servo(CameraTick& tick, const ServoCommand& c);
  /// This frame's manoeuvre; true when the episode fails this frame.
  bool run_manoeuvre(CameraTick& tick);
  // one per manoeuvre; true when the episode fails this frame
  bool search_frame(CameraTick& tick);
  bool coarse_frame(CameraTick& tick);
  bool track_frame(CameraTick& tick);
  bool descend_visual_frame(CameraTick& tick);
  bool descend_blind_frame(CameraTick& tick);
  bool intercept_frame(CameraTick& tick, const Meeting& m);  // m: this frame's plan_meeting
  bool close_frame(CameraTick& tick);
  bool lift_frame(CameraTick& tick);
  bool hold_frame(CameraTick& tick);
  /// The interception planner's meeting point and aim from this frame.
  Meeting plan_meeting(const CameraTick& tick) const;
  Eigen::Vector2d intercept_aim(const CameraTick& tick, const Eigen::Vector3d& now);
  /// The servo command of a track / visual-descent frame: IBVS's, or the servo law's.
  ServoCommand servo_command(const GraspStageOutput& out, double t);

  ServoLaw* servo_law_ = nullptr;
  ServoObserver servo_observer_;
  ArmKinematics arm_;
  TopDownIk ik_;
  PinholeIntrinsics k_;
  CubeModel cube_;
  GraspStageConfig cfg_;
  ReferenceFeatures ref_approach_;
  IbvsController ibvs_;
  FaceTrack track_;  // the face in the base frame, from the full views
  InterceptionPlanner planner_;
  SearchSweep sweep_;

  GraspManoeuvre manoeuvre_ = GraspManoeuvre::kSearch;
  double manoeuvre_start_s_ = 0.0;
  double start_s_ = std::numeric_limits<double>::quiet_NaN();
  double grasp_time_s_ = -1.0;
  double final_track_err_px_ = std::numeric_limits<double>::quiet_NaN();
  int aligned_frames_ = 0;
  bool converged_once_ = false;
  double ik_bad_since_s_ = std::numeric_limits<double>::quiet_NaN();
  double jaw_yaw_rad_ = 0.0;  // along the face's first edge; in the search, across the TCP's azimuth
  // descent / close / lift state
  double h_ref_m_ = 0.0;               // current s* height (visual descent)
  double z_cmd_m_ = 0.0;               // commanded TCP height (position manoeuvres)
  bool closing_on_intercept_ = false;  // the close began at the end of an interception
  Eigen::Vector2d hold_xy_m_ = Eigen::Vector2d::Zero();
  double lift_from_z_m_ = 0.0;
  int settled_frames_ = 0;
};

}  // namespace vsgrasp::control
