#include "control/face_track.h"

#include <algorithm>
#include <cmath>

#include "control/shuttle_prediction.h"

namespace vsgrasp::control {

bool FaceTrack::observe(double t, const FaceEstimate& f) {
  if (!f.valid) return false;
  // a fast shuttle that the estimate says has turned at the band's edge since the last view: the track
  // before the turn belongs to the other direction; start a new one, moving back along the line
  if (fast_shuttle() && seen_ && turned_since_last_view(t)) {
    samples_.clear();
    velocity_mps_ = -velocity_mps_;
  }
  samples_.push_back({t, f.centre_m});
  while (!samples_.empty() && samples_.front().t < t - cfg_.velocity_window_s - 1e-9) samples_.pop_front();
  if (fast_shuttle() && samples_.size() >= 6) drop_reversed_half();
  fit_line(t, f.centre_m);
  count_fast_view();
  centre_t_s_ = t;
  top_z_m_ = f.top_z_m;
  // jaw yaw: along the face's first edge (the IK folds it by the cube's symmetry toward the current J5)
  const std::array<int, kNumCorners> o = clockwise_order([&] {
    Corners2d xy;
    for (int i = 0; i < kNumCorners; ++i) xy[i] = f.corners_m[i].head<2>();
    return xy;
  }());
  const Eigen::Vector3d edge = f.corners_m[o[1]] - f.corners_m[o[0]];
  edge_yaw_rad_ = std::atan2(edge.y(), edge.x());
  seen_ = true;
  last_view_s_ = t;
  return true;
}

// a cube on a shuttle table, fast enough for the interception, whose track is split at its turns
bool FaceTrack::fast_shuttle() const {
  return cfg_.split_at_turns && velocity_mps_.head<2>().norm() >= cfg_.fast_speed_mps;
}

// a reversal inside the window: the older half moves against the newer one; keep the newer
void FaceTrack::drop_reversed_half() {
  const std::size_t h = samples_.size() / 2;
  const Eigen::Vector3d older = samples_[h].centre - samples_.front().centre;
  const Eigen::Vector3d newer = samples_.back().centre - samples_[h].centre;
  if (older.head<2>().dot(newer.head<2>()) < 0) samples_.erase(samples_.begin(), samples_.begin() + h);
}

// velocity: least-squares line through the centres of the window (needs >= 0.1 s of samples); without a
// fit the centre is the last view's
void FaceTrack::fit_line(double t, const Eigen::Vector3d& last_centre) {
  const double span = samples_.back().t - samples_.front().t;
  velocity_fitted_ = samples_.size() >= 3 && span >= 0.1;
  if (!velocity_fitted_) {
    centre_m_ = last_centre;
    return;
  }
  double tm = 0;
  Eigen::Vector3d pm = Eigen::Vector3d::Zero();
  for (const auto& s : samples_) {
    tm += s.t;
    pm += s.centre;
  }
  tm /= samples_.size();
  pm /= samples_.size();
  double stt = 0;
  Eigen::Vector3d stp = Eigen::Vector3d::Zero();
  for (const auto& s : samples_) {
    stt += (s.t - tm) * (s.t - tm);
    stp += (s.t - tm) * (s.centre - pm);
  }
  velocity_mps_ = stp / stt;
  velocity_mps_.z() = 0.0;                    // the tray moves in the horizontal plane
  centre_m_ = pm + velocity_mps_ * (t - tm);  // the fitted line at t (less noisy than the last sample)
  // the fit's scatter (xy): 1 sigma of the line at t and of the velocity
  double rss = 0;
  for (const auto& s : samples_) rss += (s.centre - pm - velocity_mps_ * (s.t - tm)).head<2>().squaredNorm();
  const double n = static_cast<double>(samples_.size());
  const double var = rss / std::max(1.0, n - 2.0);
  velocity_sigma_mps_ = std::sqrt(var / stt);
  centre_sigma_m_ = std::sqrt(var * (1.0 / n + (t - tm) * (t - tm) / stt));
}

// views in a row on which the cube is surely faster than fast_speed_mps (2 sigma); kept while the new
// track after a turn fills
void FaceTrack::count_fast_view() {
  if (!velocity_fitted_) return;
  const bool fast = velocity_mps_.head<2>().norm() - 2.0 * velocity_sigma_mps_ >= cfg_.fast_speed_mps;
  fast_views_ = fast ? fast_views_ + 1 : 0;
}

bool FaceTrack::turned_since_last_view(double t) const {
  const Eigen::Vector2d c = centre_m_.head<2>(), v = velocity_mps_.head<2>();
  const double dt = t - centre_t_s_;
  const auto now = shuttle_position(cfg_.reach_band, c, v, dt);
  const auto later = shuttle_position(cfg_.reach_band, c, v, dt + 1e-3);
  return now && later && (*later - *now).dot(v) < 0;
}

Eigen::Vector3d FaceTrack::predicted_centre(double t) const {
  Eigen::Vector3d p = centre_m_ + velocity_mps_ * (t - centre_t_s_);
  if (cfg_.reverses_at_reach_edge && t > centre_t_s_) {  // a shuttle table turns back at the band's edge
    if (const auto xy =
            shuttle_position(cfg_.reach_band, centre_m_.head<2>(), velocity_mps_.head<2>(), t - centre_t_s_))
      p.head<2>() = *xy;
  }
  return p;
}

}  // namespace vsgrasp::control
