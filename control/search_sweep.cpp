#include "control/search_sweep.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "control/face_back_projection.h"

namespace vsgrasp::control {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = std::numbers::pi;

}  // namespace

void SearchSweep::restart() {
  last_s_ = kNaN;
  blob_seen_s_ = kNaN;
  sweeping_ = true;
}

SearchSweep::Target SearchSweep::frame(double t, const Vector5d& q, const perception::FaceBlob& blob,
                                       std::optional<double> face_z_m, double jaw_yaw_rad, const YawIk& ik) {
  const double dt = advance(t, q);
  // 1. a partial view (blob without four corners): steer over it
  if (blob.seen) {
    const Eigen::Vector3d target = blob_target(blob, q, face_z_m.value_or(cfg_.face_z_m));
    if (target.allFinite() && ik(target, jaw_yaw_rad).ok()) {
      blob_target_m_ = target;
      blob_seen_s_ = t;
    }
  }
  const bool steering = !std::isnan(blob_seen_s_) && t - blob_seen_s_ <= cfg_.blob_hold_s;
  if (steering) {
    Target s;
    s.tcp_m = blob_target_m_;
    s.jaw_yaw_rad = std::atan2(blob_target_m_.y(), blob_target_m_.x()) + kPi / 2;
    s.ik = ik(s.tcp_m, s.jaw_yaw_rad);
    if (s.ik.ok()) {
      sweeping_ = false;
      return s;
    }
  }
  // 2. nothing in view (or the blob target out of reach): the survey pose
  return survey(dt, ik);
}

// the time since the previous search frame; 0 at the first, where the sweep starts toward the side the
// current view does not cover (the azimuth of the image centre's ray on the expected face plane; + when
// that ray misses it)
double SearchSweep::advance(double t, const Vector5d& q) {
  double dt = 0.0;
  if (std::isnan(last_s_)) {
    const double centre = cfg_.centre_deg * kPi / 180.0;
    const Eigen::Vector3d c =
        point_on_plane(arm_.base_T_camera(q), k_, Eigen::Vector2d(k_.cx, k_.cy), cfg_.face_z_m);
    cycle_rad_ = c.allFinite() && std::atan2(c.y(), c.x()) > centre ? kPi : 0.0;
  } else {
    dt = t - last_s_;
  }
  last_s_ = t;
  return dt;
}

// the waist sweeping centre +- A (a sinusoid whose peak rate is the sweep rate); after a blob it starts at
// the blob's azimuth, moving on toward that side
SearchSweep::Target SearchSweep::survey(double dt, const YawIk& ik) {
  const double a = cfg_.sweep_deg * kPi / 180.0;
  const double centre = cfg_.centre_deg * kPi / 180.0;
  const double w = cfg_.sweep_degps * kPi / 180.0 / std::max(a, 1e-6);
  if (!sweeping_) {
    const double az_b = std::atan2(blob_target_m_.y(), blob_target_m_.x()) - centre;
    const double s = std::asin(std::clamp(az_b / std::max(a, 1e-6), -1.0, 1.0));
    cycle_rad_ = az_b >= 0 ? s : kPi - s;
    sweeping_ = true;
  } else {
    cycle_rad_ += w * dt;
  }
  const double az = centre + a * std::sin(cycle_rad_);
  Target s;
  s.jaw_yaw_rad = az + kPi / 2;
  // the survey radius, pulled in 1 cm at a time (not below the target band) where the arm cannot reach it
  const auto at = [&](double radius) {
    return Eigen::Vector3d(radius * std::cos(az), radius * std::sin(az), cfg_.height_m);
  };
  double radius = cfg_.radius_m;
  while (radius - 0.01 >= cfg_.min_radius_m && !ik(at(radius), s.jaw_yaw_rad).ok()) radius -= 0.01;
  s.tcp_m = at(radius);
  s.ik = ik(s.tcp_m, s.jaw_yaw_rad);
  return s;
}

Eigen::Vector3d SearchSweep::blob_target(const perception::FaceBlob& blob, const Vector5d& q,
                                         double face_z_m) const {
  const Eigen::Vector3d p = point_on_plane(arm_.base_T_camera(q), k_, blob.centroid_px, face_z_m);
  if (!p.allFinite()) return p;
  // the pre-grasp over that point (there the face would sit at s*), its radius clamped to the reach band
  Eigen::Vector2d xy = p.head<2>();
  const double r = xy.norm();
  if (r < 1e-6) return Eigen::Vector3d::Constant(kNaN);
  xy *= std::clamp(r, cfg_.min_radius_m, cfg_.max_radius_m) / r;
  return Eigen::Vector3d(xy.x(), xy.y(), face_z_m + cfg_.approach_height_m);
}

}  // namespace vsgrasp::control
