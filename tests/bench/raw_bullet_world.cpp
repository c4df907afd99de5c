#include "tests/bench/raw_bullet_world.h"

#include "tests/bench/physics_pattern.h"

namespace vsgrasp::bench {

btCollisionShape* RawWorld::box(const btVector3& size) {
  shapes.push_back(std::make_unique<btBoxShape>(size * 0.5));
  shapes.back()->setMargin(0.001);
  return shapes.back().get();
}
btRigidBody* RawWorld::rigid(btCollisionShape* s, double mass, const btVector3& pos, int group, int mask) {
  btVector3 inertia(0, 0, 0);
  if (mass > 0) s->calculateLocalInertia(mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, s, inertia);
  info.m_startWorldTransform.setIdentity();
  info.m_startWorldTransform.setOrigin(pos);
  auto b = std::make_unique<btRigidBody>(info);
  btRigidBody* raw = b.get();
  world.addRigidBody(raw, group, mask);
  objects.push_back(std::move(b));
  return raw;
}

RawWorld::RawWorld() {
  world.setGravity(btVector3(0, 0, -9.81));
  world.getSolverInfo().m_numIterations = 50;
  const int env = 1, tray_g = 2, base_g = 4, robot = 8, cube_g = 16;
  // floor, table (top 0.10), tray (0.30 x 0.30 x 0.01), cube 50 x 50 x 30 mm, 0.1 kg
  shapes.push_back(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0));
  rigid(shapes.back().get(), 0, btVector3(0, 0, 0), env, robot | cube_g)->setFriction(0.5);
  rigid(box(btVector3(0.4, 0.8, 0.1)), 0, btVector3(0.45, 0, 0.05), env, robot | cube_g)->setFriction(0.5);
  tray = rigid(box(btVector3(0.3, 0.3, 0.01)), 0, btVector3(0.45, -0.1, 0.105), tray_g, robot | cube_g);
  tray->setCollisionFlags(tray->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  tray->setActivationState(DISABLE_DEACTIVATION);
  tray->setFriction(1.0);
  btRigidBody* cube = rigid(box(btVector3(0.05, 0.05, 0.03)), 0.1, btVector3(0.45, -0.1, 0.125), cube_g,
                            env | tray_g | robot | base_g);
  cube->setFriction(1.0);
  cube->setCollisionFlags(cube->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  cube->setActivationState(DISABLE_DEACTIVATION);
  cube->setLinearVelocity(btVector3(0, 0.01, 0));

  // links: mass, inertia, COM in link frame, joint origin in parent link frame, axis, collision box
  links = {
      {6.3,
       {0.02058, 0.04053, 0.04053},
       {0.04, 0, 0.07},
       {0, 0, 0.3},
       {0, 0, 1},
       {0.24, 0.14, 0.14},
       -1,
       false,
       -2.617993877991,
       2.617993877991,
       2.443460952792,
       120,
       2.0,
       0.5},
      {5.0,
       {0.00470833, 0.0420833, 0.0427083},
       {0.125, 0, 0},
       {0.12, 0, 0.1},
       {0, -1, 0},
       {0.31, 0.08, 0.07},
       0,
       false,
       -0.523598775598,
       1.745329251994,
       1.378810109076,
       200,
       2.0,
       0.5},
      {4.2,
       {0.002975, 0.02142, 0.021875},
       {0.1, 0, 0},
       {0.25, 0, 0},
       {0, -1, 0},
       {0.24, 0.07, 0.06},
       1,
       false,
       -2.094395102393,
       0.0,
       2.443460952792,
       100,
       1.0,
       0.3},
      {2.5,
       {0.0015, 0.00177083, 0.00177083},
       {0.035, 0, 0},
       {0.2, 0, 0},
       {0, -1, 0},
       {0.07, 0.06, 0.06},
       2,
       false,
       -3.490658503989,
       0.349065850399,
       2.844886680751,
       40,
       0.5,
       0.2},
      {1.5,
       {0.0012125, 0.002, 0.0028125},
       {0.06, 0, 0},
       {0.07, 0, 0},
       {1, 0, 0},
       {0.12, 0.09, 0.04},
       3,
       false,
       -3.141592653590,
       3.141592653590,
       3.892084231947,
       15,
       0.2,
       0.1},
      {0.05,
       {2.08333e-06, 1.20833e-05, 1.08333e-05},
       {0, 0.005, 0},
       {0.155, 0, 0},
       {0, 1, 0},
       {0.05, 0.01, 0.02},
       4,
       true,
       0,
       0.03,
       0.05,
       15,
       1.0,
       0},
      {0.05,
       {2.08333e-06, 1.20833e-05, 1.08333e-05},
       {0, -0.005, 0},
       {0.155, 0, 0},
       {0, -1, 0},
       {0.05, 0.01, 0.02},
       4,
       true,
       0,
       0.03,
       0.05,
       15,
       1.0,
       0},
  };
  const btVector3 base_com(0, 0, 0.15);
  mb = std::make_unique<btMultiBody>(7, 8.4, btVector3(0.084, 0.084, 0.042), true, false);
  for (int i = 0; i < 7; ++i) {
    const RawLink& l = links[static_cast<size_t>(i)];
    const btVector3 parent_com = l.parent < 0 ? base_com : links[static_cast<size_t>(l.parent)].com;
    const btVector3 offset = l.joint_origin - parent_com;
    if (l.prismatic) {
      mb->setupPrismatic(i, l.mass, l.inertia, l.parent, btQuaternion::getIdentity(), l.axis, offset, l.com,
                         true);
    } else {
      mb->setupRevolute(i, l.mass, l.inertia, l.parent, btQuaternion::getIdentity(), l.axis, offset, l.com,
                        true);
    }
  }
  shapes.push_back(std::make_unique<btCylinderShapeZ>(btVector3(0.1, 0.1, 0.15)));
  shapes.back()->setMargin(0.001);
  auto base_col = std::make_unique<btMultiBodyLinkCollider>(mb.get(), -1);
  base_col->setCollisionShape(shapes.back().get());
  base_col->setCollisionFlags(base_col->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
  world.addCollisionObject(base_col.get(), base_g, cube_g);
  mb->setBaseCollider(base_col.get());
  objects.push_back(std::move(base_col));
  for (int i = 0; i < 7; ++i) {
    auto col = std::make_unique<btMultiBodyLinkCollider>(mb.get(), i);
    col->setCollisionShape(box(links[static_cast<size_t>(i)].box));
    world.addCollisionObject(col.get(), robot, env | tray_g | cube_g);
    mb->getLink(i).m_collider = col.get();
    if (i >= 5) {
      col->setFriction(1.0);
      col->setSpinningFriction(0.1);
      col->setContactStiffnessAndDamping(3e4, 1e3);
      col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
    }
    objects.push_back(std::move(col));
  }
  mb->setHasSelfCollision(false);
  mb->setLinearDamping(0);
  mb->setAngularDamping(0);
  mb->finalizeMultiDof();
  btTransform base_tf;
  base_tf.setIdentity();
  base_tf.setOrigin(base_com);
  mb->setBaseWorldTransform(base_tf);
  for (int i = 0; i < 5; ++i) mb->setJointPos(i, kHome[i]);
  mb->setJointPos(5, 0.03);
  mb->setJointPos(6, 0.03);
  btAlignedObjectArray<btQuaternion> sq;
  btAlignedObjectArray<btVector3> sm;
  mb->forwardKinematics(sq, sm);
  mb->updateCollisionObjectWorldTransforms(sq, sm);
  world.addMultiBody(mb.get());
  for (int i = 0; i < 7; ++i) {
    const RawLink& l = links[static_cast<size_t>(i)];
    constraints.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(mb.get(), i, l.lower, l.upper));
    auto m = std::make_unique<btMultiBodyJointMotor>(mb.get(), i, 0, 0.0, l.effort * kDt);
    m->setErp(1.0);
    m->setRhsClamp(i >= 5 ? 3.0 * l.velocity : l.velocity);  // fingers: (1 + 10 gain) v_max, as sim::World
    motors.push_back(m.get());
    constraints.push_back(std::move(m));
    if (l.friction > 0) {
      auto f = std::make_unique<btMultiBodyJointMotor>(mb.get(), i, 0, 0.0, l.friction * kDt);
      f->setPositionTarget(0, 0);
      f->setVelocityTarget(0, 1.0);
      constraints.push_back(std::move(f));
    }
  }
  auto gear = std::make_unique<btMultiBodyGearConstraint>(mb.get(), 5, mb.get(), 6, btVector3(0, 0, 0),
                                                          btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
                                                          btMatrix3x3::getIdentity());
  gear->setGearRatio(-1);
  gear->setErp(0.2);
  gear->setMaxAppliedImpulse(200 * kDt);
  constraints.push_back(std::move(gear));
  for (auto& c : constraints) world.addMultiBodyConstraint(c.get());
}

RawWorld::~RawWorld() {
  for (auto& c : constraints) world.removeMultiBodyConstraint(c.get());
  world.removeMultiBody(mb.get());
  for (auto& o : objects) {
    if (auto* b = btRigidBody::upcast(o.get()))
      world.removeRigidBody(b);
    else
      world.removeCollisionObject(o.get());
  }
}

void RawWorld::step() {
  const double tn = t + kDt;
  btTransform tf = tray->getWorldTransform();
  tf.setOrigin(btVector3(0.45, -0.1 + 0.01 * tn, 0.105));
  tray->setWorldTransform(tf);
  mb->clearForcesAndTorques();
  for (int i = 0; i < 7; ++i) {
    const double q = i < 5 ? target(i, tn) : finger_target(tn);
    const double qd = i < 5 ? target_rate(i, tn) : 0.0;
    motors[static_cast<size_t>(i)]->setPositionTarget(q, 0.2);
    motors[static_cast<size_t>(i)]->setVelocityTarget(qd, 1.0);
    mb->addJointTorque(i, -links[static_cast<size_t>(i)].damping * mb->getJointVel(i));
  }
  world.stepSimulation(kDt, 0, kDt);
  t = tn;
}

}  // namespace vsgrasp::bench
