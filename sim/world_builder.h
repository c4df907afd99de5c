// The Bullet scene of a World (docs/design.md §5), built from its WorldConfig and RobotModel: the
// collision world and solver, ground, table, kinematic tray and cube with their collision groups, the arm
// as a multibody (multibody_builder.h), and the driven joints (motors on the reference, Coulomb friction,
// the fingers' gear coupling, the arm joints' speed stops, the pads' contact settings, the initial state).
// World (world.cpp) steps and reads it. Internal to sim/: includes Bullet.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include <memory>
#include <string>
#include <vector>

#include "sim/joint_reference.h"
#include "sim/multibody_builder.h"
#include "sim/speed_limit_solver.h"
#include "sim/urdf_model.h"
#include "sim/world_config.h"

namespace vsgrasp::sim {

// anti-windup: the reference stays within this many steps at the speed limit of the measured position
inline constexpr double kWindupSteps = 10.0;

/// One actuated joint: Bullet link index, limits, URDF dynamics, motors, reference.
struct DrivenJoint {
  int link = -1;  // RobotModel index
  int k = -1;     // Bullet link index
  JointLimits limits;
  double effort = 0, damping = 0, friction = 0;
  btMultiBodyJointMotor* motor = nullptr;           // drives the reference
  btMultiBodyJointMotor* friction_motor = nullptr;  // Coulomb friction (zero-velocity, bounded)
  JointReference ref;
};

/// The built scene; owns every Bullet object and removes them from the world before destroying them.
struct WorldScene {
  WorldConfig cfg;
  RobotModel robot;
  double dt = 0;

  // Bullet infrastructure (destroyed last, after the objects are removed)
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<SpeedLimitSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btRigidBody> ground, table, tray, cube;
  std::vector<std::unique_ptr<btRigidBody>> clutter;  // cfg.clutter's order
  BuiltMultiBody arm;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;  // motors, gear
  std::vector<std::unique_ptr<JointSpeedLimit>> speed_limits;       // solved by `solver`, not in the world

  std::vector<std::string> names;   // collision objects by user index
  std::vector<DrivenJoint> joints;  // 5 arm joints, then left and right finger
  std::vector<std::string> arm_names;
  std::vector<JointLimits> arm_limits;
  std::string finger_names[2];
  double tray_z = 0;
  int clutter_id0 = 0;  // user index of clutter_0 (after the robot's links)
  btMultiBodyConstraint* gear = nullptr;

  WorldScene(const WorldConfig& c, const RobotModel& r) : cfg(c), robot(r) {}
  WorldScene(const WorldScene&) = delete;
  WorldScene& operator=(const WorldScene&) = delete;
  ~WorldScene();

  /// Builds everything; throws std::invalid_argument (a bad config) or UrdfError (joints that cannot be
  /// driven), naming the field. What was added before the throw is removed by the destructor.
  void build();
  /// The arm's link transforms and colliders after its joint state was set.
  void refresh_kinematics();

 private:
  void add_scene();
  void add_clutter();
  btRigidBody* add_rigid(const Geometry& g, double mass, const Eigen::Isometry3d& pose, int id, int group,
                         int mask);
  void add_joints();
  DrivenJoint make_joint(const std::string& joint_name);
  void add_motors();
  void add_finger_gear();
  void add_speed_limits();
  void set_pads();
  void set_initial_state();
};

}  // namespace vsgrasp::sim
