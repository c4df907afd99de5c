// Plain settings for sim::World, with the defaults documented in docs/sim.md. Every field can be
// filled from a scenario file; nothing here touches Bullet.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/tray_motion.h"

namespace vsgrasp::sim {

/// Each arm joint's speed stop holds |q̇| <= (1 + kSpeedStopMargin) x its Table 1 speed (docs/sim.md,
/// Motors). The margin is the motors' own overshoot of a rate-limited reference in normal motion (worst
/// 0.5 %, J4): the stop catches what a motor at its effort bound cannot hold, not the motors' tracking.
inline constexpr double kSpeedStopMargin = 0.005;

/// Physics stepping (docs/design.md §5: 240 Hz, 50 solver iterations, one fixed step per step()).
struct PhysicsConfig {
  double dt_s = 1.0 / 240.0;
  int solver_iterations = 50;
  double gravity_mps2 = 9.81;  // along world -z
  /// Motor position gain g (Bullet kp with erp = 1): the motor drives the joint toward the velocity
  /// v* = g (q_ref - q)/dt + qd_ref, clamped to the joint's speed limit; 0 < g < 2, time constant dt/g.
  double motor_position_gain = 0.2;
  /// Velocity commands taper to zero toward a joint limit: |qd| <= limit_taper_per_s * (distance to limit).
  double limit_taper_per_s = 20.0;
  /// Position targets sent every n steps (a controller's command period) are interpolated: each one is
  /// reached n steps after it arrives, at constant speed, instead of in one step. n is the number of
  /// steps since the previous target, at most this long [s]; 0 = no interpolation. Without it the joint
  /// reference jumps to each 48 Hz target in one 240 Hz step and the TCP moves in pulses of ~70 m/s^2,
  /// which shake a held cube out of the jaws (docs/facts.md, the grip).
  double max_interpolation_s = 0.1;
  /// Tolerance for "diverged": any joint or cube speed above this [m/s or rad/s], or a non-finite state.
  double divergence_speed = 100.0;
};

/// The static table: a box resting on the floor (z = 0) whose top face is at top_z_m.
/// Default: centred 0.45 m in front of the J1 axis, top at 0.10 m, so that the cube on the tray lies in
/// the arm's top-down reach band (about 0.35-0.57 m from the J1 axis at this height, docs/sim.md).
struct TableConfig {
  Eigen::Vector2d centre_xy_m = Eigen::Vector2d(0.45, 0.0);
  Eigen::Vector2d size_xy_m = Eigen::Vector2d(0.40, 0.80);
  double top_z_m = 0.10;
  double friction = 0.5;
  Eigen::Vector3f rgb = Eigen::Vector3f(0.55f, 0.45f, 0.35f);
};

/// The kinematic tray: a thin box resting on the table top, translated (never rotated) along
/// `motion`, which gives the position of its centre in the world xy plane.
struct TrayConfig {
  Eigen::Vector3d size_m = Eigen::Vector3d(0.30, 0.30, 0.01);  // x, y, thickness
  double friction = 1.0;
  TrayMotion motion = TrayMotion::line(Eigen::Vector2d(0.45, -0.10), Eigen::Vector2d(0.0, 1.0), 0.010);
  Eigen::Vector3f rgb = Eigen::Vector3f(0.15f, 0.15f, 0.18f);
};

/// The dynamic cube (the paper's 50 x 50 x 30 mm object). It starts resting on the tray, centred at
/// offset_on_tray_xy_m from the tray centre, turned by yaw_rad about z, moving with the tray.
struct CubeConfig {
  Eigen::Vector3d size_m = Eigen::Vector3d(0.050, 0.050, 0.030);  // x, y, height
  double mass_kg = 0.1;
  double friction = 1.0;
  Eigen::Vector2d offset_on_tray_xy_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
  Eigen::Vector3f rgb = Eigen::Vector3f(0.20f, 0.35f, 0.80f);      // sides
  Eigen::Vector3f top_rgb = Eigen::Vector3f(0.95f, 0.95f, 0.95f);  // +z face, the one with the 4 features
};

/// A clutter box (docs/sim.md, "Clutter"): a box resting on the table top, named clutter_<index>. With
/// kinematic false a dynamic body of mass_kg (the hand can push it, the tray can shove it); with kinematic
/// true it slides along `motion` like the tray (nothing pushes it back).
struct ClutterBoxConfig {
  Eigen::Vector3d size_m = Eigen::Vector3d(0.050, 0.050, 0.030);
  double mass_kg = 0.1;
  double friction = 1.0;
  double yaw_rad = 0.0;
  bool kinematic = false;
  TrayMotion motion = TrayMotion::stationary(Eigen::Vector2d(0.45, 0.25));  // its centre in world xy
  Eigen::Vector3f rgb = Eigen::Vector3f(0.85f, 0.75f, 0.10f);
  Eigen::Vector3f top_rgb = Eigen::Vector3f(0.85f, 0.75f, 0.10f);  // +z face
};

/// The parallel gripper (finger_left_joint / finger_right_joint, coupled 1:1 by a gear constraint).
struct GripperConfig {
  /// Squeeze force of each finger [N] (capped by the URDF effort, 15 N for the RV-M2 hand).
  double force_n = 15.0;
  /// Opening between the inner faces at the start [m], 0..0.06.
  double initial_opening_m = 0.06;
  /// Contact properties of the finger pads (docs/design.md §5, the settings that held the cube).
  double pad_friction = 1.0;
  double pad_spinning_friction = 0.1;
  double pad_contact_stiffness = 3e4;  // [N/m]; <= 0: Bullet's rigid contact (erp2, no cfm)
  double pad_contact_damping = 1e3;    // [N s/m]
};

/// Names of the robot's parts the world drives. The 5 arm joints are in this order everywhere.
struct RobotNames {
  std::vector<std::string> arm_joints = {"joint1_waist", "joint2_shoulder", "joint3_elbow",
                                         "joint4_wrist_pitch", "joint5_wrist_roll"};
  std::string finger_left_joint = "finger_left_joint";
  std::string finger_right_joint = "finger_right_joint";
};

struct WorldConfig {
  std::string urdf_path;  // empty: default_urdf_path() (assets/rvm2/rvm2.urdf)
  RobotNames names;
  /// Arm joint angles at the start [rad], 5 values (J1..J5). Default: a top-down "home" pose
  /// (theta2 = 45, theta3 = -90, theta4 = -45 deg: hand vertical, TCP 0.44 m out, 0.195 m high).
  std::vector<double> initial_q = {0.0, 0.785398163397, -1.570796326795, -0.785398163397, 0.0};
  PhysicsConfig physics;
  TableConfig table;
  TrayConfig tray;
  CubeConfig cube;
  GripperConfig gripper;
  std::vector<ClutterBoxConfig> clutter;  // none by default
  bool ground_plane = true;               // a static floor at z = 0 (body "ground")
};

}  // namespace vsgrasp::sim
