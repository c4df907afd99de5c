// Trajectories of the tray centre in the world xy plane (the paper moves the object in the XY plane at
// 10 mm/s). Pure functions of time; the tray translates and never turns.
#pragma once

#include <Eigen/Core>

namespace vsgrasp::sim {

struct TrayMotion {
  enum class Kind { kStationary, kLine, kConstantAcceleration, kCircle, kShuttle };

  Kind kind = Kind::kStationary;
  Eigen::Vector2d start_xy_m = Eigen::Vector2d::Zero();  // position at t = 0 (all kinds but circle)
  Eigen::Vector2d velocity0_mps = Eigen::Vector2d::Zero();
  Eigen::Vector2d accel_mps2 = Eigen::Vector2d::Zero();
  Eigen::Vector2d centre_xy_m = Eigen::Vector2d::Zero();  // circle
  double radius_m = 0;
  double angular_speed_radps = 0;  // > 0 counter-clockwise seen from above
  double phase0_rad = 0;
  double shuttle_back_m = 0, shuttle_forward_m = 0;  // shuttle: the ends behind and ahead of the start

  /// Stays at p.
  static TrayMotion stationary(const Eigen::Vector2d& p_m);
  /// p(t) = start + speed * t * direction/|direction|. Throws std::invalid_argument for a zero direction.
  static TrayMotion line(const Eigen::Vector2d& start_m, const Eigen::Vector2d& direction, double speed_mps);
  /// p(t) = start + v0 t + a t^2 / 2.
  static TrayMotion constant_acceleration(const Eigen::Vector2d& start_m, const Eigen::Vector2d& v0_mps,
                                          const Eigen::Vector2d& a_mps2);
  /// p(t) = centre + radius (cos(phase0 + w t), sin(phase0 + w t)). Throws for radius <= 0.
  static TrayMotion circle(const Eigen::Vector2d& centre_m, double radius_m, double angular_speed_radps,
                           double phase0_rad = 0);

  /// A shuttle table: from start along direction at `speed_mps` to `forward_m` ahead, back to `back_m`
  /// behind the start, and so on (the velocity reverses at each end). Throws for a zero direction or
  /// an empty stroke (back_m + forward_m <= 0, either negative).
  static TrayMotion shuttle(const Eigen::Vector2d& start_m, const Eigen::Vector2d& direction,
                            double speed_mps, double back_m, double forward_m);

  /// Position of the tray centre at time t [m].
  Eigen::Vector2d position_xy(double t_s) const;
  /// Velocity of the tray centre at time t [m/s].
  Eigen::Vector2d velocity_xy(double t_s) const;
};

}  // namespace vsgrasp::sim
