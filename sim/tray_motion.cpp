#include "sim/tray_motion.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vsgrasp::sim {

TrayMotion TrayMotion::stationary(const Eigen::Vector2d& p_m) {
  TrayMotion m;
  m.kind = Kind::kStationary;
  m.start_xy_m = p_m;
  return m;
}

TrayMotion TrayMotion::line(const Eigen::Vector2d& start_m, const Eigen::Vector2d& direction,
                            double speed_mps) {
  if (!(direction.norm() > 1e-12)) {
    throw std::invalid_argument("TrayMotion::line: direction must be non-zero, got (" +
                                std::to_string(direction.x()) + ", " + std::to_string(direction.y()) + ")");
  }
  TrayMotion m;
  m.kind = Kind::kLine;
  m.start_xy_m = start_m;
  m.velocity0_mps = speed_mps * direction.normalized();
  return m;
}

TrayMotion TrayMotion::constant_acceleration(const Eigen::Vector2d& start_m, const Eigen::Vector2d& v0_mps,
                                             const Eigen::Vector2d& a_mps2) {
  TrayMotion m;
  m.kind = Kind::kConstantAcceleration;
  m.start_xy_m = start_m;
  m.velocity0_mps = v0_mps;
  m.accel_mps2 = a_mps2;
  return m;
}

TrayMotion TrayMotion::circle(const Eigen::Vector2d& centre_m, double radius_m, double angular_speed_radps,
                              double phase0_rad) {
  if (!(radius_m > 0)) {
    throw std::invalid_argument("TrayMotion::circle: radius must be > 0 m, got " + std::to_string(radius_m));
  }
  TrayMotion m;
  m.kind = Kind::kCircle;
  m.centre_xy_m = centre_m;
  m.radius_m = radius_m;
  m.angular_speed_radps = angular_speed_radps;
  m.phase0_rad = phase0_rad;
  return m;
}

TrayMotion TrayMotion::shuttle(const Eigen::Vector2d& start_m, const Eigen::Vector2d& direction,
                               double speed_mps, double back_m, double forward_m) {
  if (!(back_m >= 0 && forward_m >= 0 && back_m + forward_m > 0)) {
    throw std::invalid_argument("TrayMotion::shuttle: the stroke must be > 0 m, got back " +
                                std::to_string(back_m) + " m, forward " + std::to_string(forward_m) + " m");
  }
  TrayMotion m = line(start_m, direction, speed_mps);
  m.kind = Kind::kShuttle;
  m.shuttle_back_m = back_m;
  m.shuttle_forward_m = forward_m;
  return m;
}

namespace {

/// Shuttle: the distance travelled, folded into the stroke: (offset from the start, +1 / -1 direction).
std::pair<double, double> shuttle_state(const TrayMotion& m, double t) {
  const double stroke = m.shuttle_back_m + m.shuttle_forward_m;
  const double unfolded = std::fmod(m.shuttle_back_m + m.velocity0_mps.norm() * t, 2 * stroke);
  return unfolded <= stroke ? std::pair{unfolded - m.shuttle_back_m, 1.0}
                            : std::pair{2 * stroke - unfolded - m.shuttle_back_m, -1.0};
}

}  // namespace

Eigen::Vector2d TrayMotion::position_xy(double t) const {
  switch (kind) {
    case Kind::kStationary:
      return start_xy_m;
    case Kind::kLine:
      return start_xy_m + velocity0_mps * t;
    case Kind::kConstantAcceleration:
      return start_xy_m + velocity0_mps * t + 0.5 * accel_mps2 * t * t;
    case Kind::kCircle: {
      const double a = phase0_rad + angular_speed_radps * t;
      return centre_xy_m + radius_m * Eigen::Vector2d(std::cos(a), std::sin(a));
    }
    case Kind::kShuttle: {
      const double speed = velocity0_mps.norm();
      if (speed == 0) return start_xy_m;
      return start_xy_m + velocity0_mps / speed * shuttle_state(*this, t).first;
    }
  }
  return start_xy_m;
}

Eigen::Vector2d TrayMotion::velocity_xy(double t) const {
  switch (kind) {
    case Kind::kStationary:
      return Eigen::Vector2d::Zero();
    case Kind::kLine:
      return velocity0_mps;
    case Kind::kConstantAcceleration:
      return velocity0_mps + accel_mps2 * t;
    case Kind::kCircle: {
      const double a = phase0_rad + angular_speed_radps * t;
      return radius_m * angular_speed_radps * Eigen::Vector2d(-std::sin(a), std::cos(a));
    }
    case Kind::kShuttle:
      return velocity0_mps * shuttle_state(*this, t).second;
  }
  return Eigen::Vector2d::Zero();
}

}  // namespace vsgrasp::sim
