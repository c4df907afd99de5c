// The cube's top face as the grasp stage knows it from full views (docs/closed_loop.md): the track of
// back-projected face centres in the base frame over the last velocity_window_s, its least-squares line
// (the velocity, the centre at the last view, 1 sigma of both), the face plane's height, the yaw of the
// face's first edge, and the centre the estimate predicts for a later time: along the line, or on a shuttle
// table folded back at the reach band's edges (control/shuttle_prediction.h).
#pragma once

#include <Eigen/Core>
#include <deque>
#include <limits>

#include "common/reach_band.h"
#include "control/face_back_projection.h"

namespace vsgrasp::control {

struct FaceTrackConfig {
  double velocity_window_s = 0.3;  // the line fit's window of face centres
  // "fast": the fitted speed above this by 2 sigma (counted in fast_views()); on a shuttle table the
  // track of a cube at least this fast is split at its turns (split_at_turns)
  double fast_speed_mps = 0.075;
  vsgrasp::ReachBand reach_band;        // the band the cube's centre stays in
  bool reverses_at_reach_edge = false;  // a shuttle table: the prediction folds back at the band's edges
  bool split_at_turns = false;          // drop the track before a predicted or seen turn of a fast shuttle
};

class FaceTrack {
 public:
  explicit FaceTrack(const FaceTrackConfig& config) : cfg_(config) {}

  /// A full view of the face at time t; an invalid estimate is ignored (returns false).
  bool observe(double t, const FaceEstimate& face);

  /// The estimated face centre at time t (the fitted line's, extrapolated; folded on a shuttle table).
  Eigen::Vector3d predicted_centre(double t) const;
  /// True when the shuttle prediction from the last fit moves back along its line at t (a turn between).
  bool turned_since_last_view(double t) const;

  bool seen() const { return seen_; }                    // a face has been observed
  double last_view_s() const { return last_view_s_; }    // NaN before the first view
  double top_z_m() const { return top_z_m_; }            // the face plane's height (0 before the first view)
  double edge_yaw_rad() const { return edge_yaw_rad_; }  // yaw of the last view's first edge (clockwise)
  const Eigen::Vector3d& velocity_mps() const { return velocity_mps_; }
  /// 1 sigma of the fitted centre at the last view and of the velocity (0 before a fit).
  double centre_sigma_m() const { return centre_sigma_m_; }
  double velocity_sigma_mps() const { return velocity_sigma_mps_; }
  /// Full views in a row with the speed surely (2 sigma) above fast_speed_mps (kept while a new track
  /// after a turn fills).
  int fast_views() const { return fast_views_; }

 private:
  struct Sample {
    double t;
    Eigen::Vector3d centre;
  };
  bool fast_shuttle() const;
  void drop_reversed_half();
  void fit_line(double t, const Eigen::Vector3d& last_centre);
  void count_fast_view();

  FaceTrackConfig cfg_;
  std::deque<Sample> samples_;
  Eigen::Vector3d centre_m_ = Eigen::Vector3d::Zero();  // at centre_t_s_
  double centre_t_s_ = 0.0;
  Eigen::Vector3d velocity_mps_ = Eigen::Vector3d::Zero();
  double centre_sigma_m_ = 0.0, velocity_sigma_mps_ = 0.0;
  bool velocity_fitted_ = false;
  int fast_views_ = 0;
  double top_z_m_ = 0.0;
  double edge_yaw_rad_ = 0.0;
  bool seen_ = false;
  double last_view_s_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace vsgrasp::control
