// Grasp success judged from contacts (docs/design.md §10). Pure logic over per-step samples, so it is
// tested without a simulator; the episode runner fills the samples from the world's contacts.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "runs/controllers/outcome.h"
#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {

/// What the judge needs from one physics step (ground truth: judging only, never the controller's).
struct JudgeSample {
  double time_s = 0;
  double left_force_n = 0;  // summed normal force between the left finger and the cube
  double right_force_n = 0;
  Eigen::Vector3d left_normal = Eigen::Vector3d::Zero();   // force-weighted contact normal on the cube
  Eigen::Vector3d right_normal = Eigen::Vector3d::Zero();  // (world frame, pointing into the cube)
  bool cube_touches_support = false;                       // any contact with tray or table
  double cube_rise_m = 0;  // cube centre height minus its height before the lift
  Eigen::Vector3d cube_in_tcp_m = Eigen::Vector3d::Zero();  // cube centre in the TCP frame
};

/// Result of judging one sample: empty while all holds, else the failure and a reason.
struct JudgeFailure {
  EpisodeOutcome outcome = EpisodeOutcome::kDropped;
  std::string reason;
};

/// Judges the hold phase, and only the judge declares success: every sample from hold start for hold_s
/// must show both fingers touching with opposing normals, no support contact, the cube risen by lift_m
/// (within tolerance), and the cube within max_slip_m of where it sat in the hand at hold start. A
/// controller can end an episode early, but without a whole watched hold it is not a success.
class HoldJudge {
 public:
  /// hold_s > 0 (the scenario reader enforces >= 0.5 s); throws std::invalid_argument otherwise.
  HoldJudge(const JudgeSpec& spec, double lift_m, double hold_s);

  /// Feeds one sample; returns the first failure seen (and keeps returning it).
  std::optional<JudgeFailure> observe(const JudgeSample& sample);
  /// Seconds of hold watched so far (last sample time − first sample time).
  double watched_s() const { return samples_ ? last_t_ - first_t_ : 0.0; }
  /// True once hold_s has been watched without a failure: the episode is a success.
  bool succeeded() const { return !failure_ && samples_ > 0 && watched_s() >= hold_s_ - 1e-9; }
  double hold_s() const { return hold_s_; }

  /// Worst cube-vs-hand displacement seen so far, m.
  double max_slip_m() const { return max_slip_m_; }
  int samples() const { return samples_; }

 private:
  JudgeSpec spec_;
  double lift_m_;
  double hold_s_;
  double first_t_ = 0, last_t_ = 0;
  int samples_ = 0;
  Eigen::Vector3d cube_in_tcp_at_start_ = Eigen::Vector3d::Zero();
  double max_slip_m_ = 0;
  std::optional<JudgeFailure> failure_;
};

}  // namespace vsgrasp::runs
