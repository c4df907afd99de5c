// The command side of one simulated joint: turns a position or velocity command into a reference
// (q_ref, qd_ref) that never moves faster than the joint's speed limit nor leaves its range. The joint
// motor then tracks the reference (sim::World). Pure arithmetic, no Bullet.
#pragma once

namespace vsgrasp::sim {

struct JointLimits {
  double lower = 0, upper = 0;  // range [rad] or [m]
  bool limited = true;          // false: continuous joint, range ignored
  double max_speed = 0;         // [rad/s] or [m/s], > 0
};

class JointReference {
 public:
  enum class Mode { kPosition, kVelocity };

  /// Holds position q from now on (reference q, speed 0). Used at start and after a teleport.
  void reset(double q);
  /// Move to q_target (clamped to the range) at no more than max_speed, evenly over interval_steps
  /// steps (the time until the next target is due): a stream of targets sent every few steps becomes
  /// a continuous motion rather than one jump per target. 1 = reach it in one step where the speed allows.
  void command_position(double q_target, int interval_steps = 1);
  /// Move at qd (clamped to +-max_speed, and tapered to 0 toward a limit in advance()).
  void command_velocity(double qd);

  /// One step of length dt [s] given the measured position q. Position mode: qd_ref = clamp((target -
  /// q_ref)/(n dt), +-max_speed), n = the steps left of the command's interval (at least 1). Velocity mode:
  /// qd_ref = the clamped command, limited toward a limit to taper_per_s * (distance of q_ref to it). Then
  /// q_ref += qd_ref dt, clamped to the range and to q +- windup (so a blocked joint does not build up an
  /// error it would later release).
  void advance(const JointLimits& limits, double q, double dt, double taper_per_s, double windup);

  double q_ref() const { return q_ref_; }
  double qd_ref() const { return qd_ref_; }
  Mode mode() const { return mode_; }
  double target() const { return target_; }

 private:
  Mode mode_ = Mode::kPosition;
  double target_ = 0;  // position target or velocity command
  double q_ref_ = 0, qd_ref_ = 0;
  int interval_steps_ = 1, steps_done_ = 0;  // position mode: the current target's interval
};

}  // namespace vsgrasp::sim
