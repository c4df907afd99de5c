// The simulated RV-M2 world: the arm and gripper (a Bullet btMultiBody built from the URDF), a static
// table, a kinematic tray moving along a trajectory, and a dynamic cube carried by the tray's friction.
// Fixed 240 Hz steps; joint commands limited to the paper's Table 1; contacts and ground truth for the
// judge. Bullet stays behind the pimpl: this header includes no Bullet header.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>
#include "common/arm_joint_count.h"

#include "sim/contact.h"
#include "sim/joint_reference.h"
#include "sim/render/scene.h"
#include "sim/urdf_model.h"
#include "sim/world_config.h"

namespace vsgrasp::sim {

enum class Finger { kLeft, kRight };

/// The constraint solver's settings (Bullet's btContactSolverInfo), as the world steps with them.
struct SolverSettings {
  int iterations = 0;
  double erp = 0, erp2 = 0;  // position correction of rigid and multibody contacts
  double friction_erp = 0;   // position correction of friction anchors
  double global_cfm = 0, friction_cfm = 0;
  bool split_impulse = false;
  double split_impulse_threshold_m = 0;
  bool warmstarting = false, articulated_warmstarting = false;
  double warmstarting_factor = 0, articulated_warmstarting_factor = 0;
  /// Two friction rows per contact point; without it one row only (see docs/design.md §5).
  bool two_friction_directions = false;
  /// Multibody contacts with two rows: one coupled cone |f| <= mu N (true) or two separate boxes.
  bool cone_friction = false;
  int solver_mode = 0;  // the raw SOLVER_* bit mask
};

/// What drove the jaws in the last step [N]: the constraint impulses / dt along each finger's joint
/// coordinate (positive = opening).
struct GripperDrive {
  double motor_force_n[2] = {0, 0};    // finger motors, left and right
  double gear_force_n[2] = {0, 0};     // the gear constraint's share on each finger
  double limit_force_n[2] = {0, 0};    // the joint-limit constraints (0 where the joint is inside its range)
  double damping_force_n[2] = {0, 0};  // the explicit joint damping -b qd
};

/// One episode's physics world. Owns every Bullet object (RAII), is non-copyable, and is meant to be
/// rebuilt per episode (docs/design.md §3): two fresh worlds given the same config and the same
/// command sequence produce bit-identical states.
///
/// Joint vectors have kNumArmJoints = 5 entries in the order J1 waist, J2 shoulder, J3 elbow, J4 wrist
/// pitch, J5 wrist roll [rad, rad/s]; the angles follow the URDF zero-pose convention (paper Table 1).
/// Entry points check sizes and throw std::invalid_argument ("expected 5 joint values, got N").
class World {
 public:
  static constexpr int kNumArmJoints = vsgrasp::kNumArmJoints;  // common/arm_joint_count.h

  /// Loads config.urdf_path (default assets/rvm2/rvm2.urdf) and builds the world.
  /// Throws UrdfError for a bad URDF and std::invalid_argument for a bad config (the message names
  /// the field and the value).
  explicit World(const WorldConfig& config = WorldConfig{});
  /// Builds from an already loaded robot (config.urdf_path is ignored).
  World(const WorldConfig& config, const RobotModel& robot);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  // --- stepping --------------------------------------------------------------------------------
  /// One fixed physics step of dt: moves the tray to its pose at t + dt, advances the joint references,
  /// sets the motors, applies joint damping, then btMultiBodyDynamicsWorld::stepSimulation(dt, 0).
  void step();
  void step(int n);
  double time_s() const;
  std::int64_t step_count() const;
  double dt_s() const;
  /// True once any joint or cube state became non-finite or faster than physics.divergence_speed;
  /// stays true (a diverged episode is an outcome, not a crash).
  bool diverged() const;

  // --- arm joints ------------------------------------------------------------------------------
  const std::vector<std::string>& arm_joint_names() const;
  /// URDF range and speed limit of each arm joint (5 entries).
  const std::vector<JointLimits>& arm_limits() const;
  Eigen::VectorXd joint_positions() const;   // 5 [rad]
  Eigen::VectorXd joint_velocities() const;  // 5 [rad/s]
  /// Position targets [rad], 5 values: clamped to the range; the reference moves toward them at no
  /// more than each joint's speed limit (Table 1).
  void set_position_targets(const Eigen::VectorXd& q);
  /// Velocity targets [rad/s], 5 values: clamped to the speed limit and tapered to 0 toward a limit.
  void set_velocity_targets(const Eigen::VectorXd& qd);
  /// Teleport (tests, initialisation): sets the 5 joint angles (clamped to the range), zero velocities,
  /// and holds the new pose. Updates link and collider poses at once.
  void set_joint_positions(const Eigen::VectorXd& q);
  /// The motors' current reference (q_ref), 5 values [rad].
  Eigen::VectorXd joint_references() const;

  // --- gripper ---------------------------------------------------------------------------------
  /// Target opening between the inner faces [m], clamped to [0, max]; fingers move at their URDF
  /// speed and push with at most gripper.force_n each. open() = max, close() = 0 (squeeze).
  void set_gripper_target(double opening_m);
  void open_gripper();
  void close_gripper();
  /// Distance between the inner faces of the two jaws [m] (= q_left + q_right).
  double gripper_opening_m() const;
  double gripper_max_opening_m() const;
  /// Teleport the fingers to an opening [m] (zero velocity) and hold it.
  void set_gripper_opening(double opening_m);
  const std::string& finger_link_name(Finger f) const;

  // --- ground truth (judging, logging, tests; never for the controllers) ------------------------
  Eigen::Isometry3d cube_pose() const;            // world_T_cube (centre, cube axes)
  Eigen::Vector3d cube_linear_velocity() const;   // [m/s], world
  Eigen::Vector3d cube_angular_velocity() const;  // [rad/s], world
  /// Bullet activation state of the cube is active (not sleeping); always so with DISABLE_DEACTIVATION.
  bool cube_awake() const;
  /// Teleport the cube (tests): pose and world velocities.
  void set_cube_state(const Eigen::Isometry3d& world_T_cube,
                      const Eigen::Vector3d& linear_mps = Eigen::Vector3d::Zero(),
                      const Eigen::Vector3d& angular_radps = Eigen::Vector3d::Zero());
  Eigen::Isometry3d tray_pose() const;    // world_T_tray (centre of the box)
  Eigen::Vector3d tray_velocity() const;  // [m/s], from the trajectory
  /// Clutter boxes (WorldConfig::clutter, named clutter_<index>): how many, and world_T_box of one
  /// (throws std::out_of_range for an index past the last).
  std::size_t clutter_count() const;
  Eigen::Isometry3d clutter_pose(std::size_t index) const;
  /// Height of the tray's top surface [m].
  double tray_top_z_m() const;
  /// World pose of a URDF link frame or a massless frame (e.g. "tcp", "camera_optical", "hand_link").
  /// Throws std::invalid_argument for an unknown name (the message lists the known ones).
  Eigen::Isometry3d frame_pose(const std::string& name) const;

  // --- contacts --------------------------------------------------------------------------------
  /// Every contact point of the last step. Bodies: URDF link names, "table", "tray", "cube", "ground",
  /// "clutter_<index>".
  std::vector<Contact> contacts() const;
  /// The points between bodies a and b, oriented so that body_a == a (normal on b points toward a).
  std::vector<Contact> contacts_between(const std::string& a, const std::string& b) const;
  /// contacts_between("cube", finger link): normals point from the finger into the cube.
  std::vector<Contact> cube_finger_contacts(Finger f) const;
  /// The cube's contacts with its supports (tray, table, ground), oriented with body_a == "cube".
  std::vector<Contact> cube_support_contacts() const;

  // --- diagnostics (tests, benches) --------------------------------------------------------------
  SolverSettings solver_settings() const;
  GripperDrive gripper_drive() const;
  /// A constant force [N], world, on the cube's centre at every step until changed (0 = none).
  void set_cube_external_force(const Eigen::Vector3d& force_n);

  // --- rendering, model ------------------------------------------------------------------------
  /// Every visual primitive with its world pose and colour: URDF <visual>s (box, cylinder; spheres
  /// are skipped: render::Shape has none), the table, the tray, the cube (top face coloured) and the clutter
  /// boxes (likewise).
  render::Scene visual_scene() const;
  const RobotModel& robot() const;
  const WorldConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vsgrasp::sim
