// A raw Bullet world holding the same bodies, constraints and contact settings as sim::World's default
// scene (RV-M2 of assets/rvm2/rvm2.urdf typed in, table, moving tray, cube, motors active), built with
// plain Bullet calls and none of vsgrasp's code: the floor the physics step is measured against.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <memory>
#include <vector>

namespace vsgrasp::bench {

struct RawLink {
  double mass;
  btVector3 inertia, com, joint_origin, axis, box;  // box: full size; base uses a cylinder
  int parent;
  bool prismatic;
  double lower, upper, velocity, effort, damping, friction;
};

/// Stepped like sim::World (stepSimulation(dt, 0, dt)), commanded with physics_pattern.h's targets.
struct RawWorld {
  RawWorld();
  ~RawWorld();
  RawWorld(const RawWorld&) = delete;
  RawWorld& operator=(const RawWorld&) = delete;

  /// One 1/240 s step: tray moved, motor targets of the command pattern at t + dt, joint damping.
  void step();

  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::unique_ptr<btMultiBody> mb;
  std::vector<btMultiBodyJointMotor*> motors;
  std::vector<RawLink> links;
  btRigidBody* tray = nullptr;
  double t = 0;

 private:
  btCollisionShape* box(const btVector3& size);
  btRigidBody* rigid(btCollisionShape* s, double mass, const btVector3& pos, int group, int mask);
};

}  // namespace vsgrasp::bench
