#include "sim/world_builder.h"

#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>

#include <algorithm>
#include <stdexcept>

#include "common/arm_joint_count.h"
#include "sim/contact.h"

namespace vsgrasp::sim {
namespace {

// collision groups (own bits; every object is added with an explicit group and mask)
constexpr int kGroupEnv = 1;        // ground, table
constexpr int kGroupTray = 2;       // kinematic tray
constexpr int kGroupRobotBase = 4;  // the fixed base column
constexpr int kGroupRobot = 8;      // moving links
constexpr int kGroupCube = 16;
constexpr int kGroupClutter = 32;  // clutter boxes (none unless WorldConfig::clutter has some)
constexpr int kMaskEnv = kGroupRobot | kGroupCube | kGroupClutter;
constexpr int kMaskTray = kGroupRobot | kGroupCube | kGroupClutter;
constexpr int kMaskRobotBase = kGroupCube | kGroupClutter;
constexpr int kMaskRobot = kGroupEnv | kGroupTray | kGroupCube | kGroupClutter;
constexpr int kMaskCube = kGroupEnv | kGroupTray | kGroupRobot | kGroupRobotBase | kGroupClutter;
constexpr int kMaskClutter =
    kGroupEnv | kGroupTray | kGroupRobotBase | kGroupRobot | kGroupCube | kGroupClutter;

// user indices of the scene bodies (WorldScene::names); robot links use kRobotOffset + link index
constexpr int kIdGround = 0, kIdTable = 1, kIdTray = 2, kIdCube = 3, kRobotOffset = 4;

// gear coupling of the fingers: impulse bound [N s per step, times 1/dt = N] and position correction
constexpr double kGearMaxForceN = 200.0;
constexpr double kGearErp = 0.2;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("sim::World: " + what);
}

}  // namespace

WorldScene::~WorldScene() {
  if (!world) return;
  for (auto& c : constraints) world->removeMultiBodyConstraint(c.get());
  remove_multibody(arm, *world);
  for (auto& b : clutter) world->removeRigidBody(b.get());
  for (btRigidBody* b : {cube.get(), tray.get(), table.get(), ground.get()}) {
    if (b) world->removeRigidBody(b);
  }
  world.reset();
}

void WorldScene::build() {
  const PhysicsConfig& ph = cfg.physics;
  require(ph.dt_s > 0 && ph.dt_s <= 0.05,
          "physics.dt_s must be in (0, 0.05] s, got " + std::to_string(ph.dt_s));
  require(ph.solver_iterations > 0, "physics.solver_iterations must be > 0");
  require(ph.max_interpolation_s >= 0 && ph.max_interpolation_s <= 1,
          "physics.max_interpolation_s must be in [0, 1] s, got " + std::to_string(ph.max_interpolation_s));
  require(ph.motor_position_gain > 0 && ph.motor_position_gain < 2,
          "physics.motor_position_gain must be in (0, 2), got " + std::to_string(ph.motor_position_gain));
  dt = ph.dt_s;

  collision_config = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher = std::make_unique<btCollisionDispatcher>(collision_config.get());
  broadphase = std::make_unique<btDbvtBroadphase>();
  solver = std::make_unique<SpeedLimitSolver>();
  world = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), broadphase.get(), solver.get(),
                                                     collision_config.get());
  world->setGravity(btVector3(0, 0, -ph.gravity_mps2));
  world->getSolverInfo().m_numIterations = ph.solver_iterations;

  names = {kGroundName, kTableName, kTrayName, kCubeName};
  for (const auto& l : robot.links) names.push_back(l.name);
  clutter_id0 = static_cast<int>(names.size());
  for (std::size_t i = 0; i < cfg.clutter.size(); ++i) names.push_back(clutter_name(i));

  add_scene();
  arm = build_multibody(robot, Eigen::Isometry3d::Identity(), *world,
                        {kGroupRobotBase, kMaskRobotBase, kGroupRobot, kMaskRobot}, kRobotOffset);
  add_joints();
  add_clutter();  // last: with no clutter the world is built as before, object for object
}

void WorldScene::add_scene() {
  const TableConfig& tc = cfg.table;
  const TrayConfig& tr = cfg.tray;
  const CubeConfig& cc = cfg.cube;
  require(tc.top_z_m > 0,
          "table.top_z_m must be > 0 m (the table stands on the floor), got " + std::to_string(tc.top_z_m));
  require(tc.size_xy_m.minCoeff() > 0, "table.size_xy_m must be positive");
  require(tr.size_m.minCoeff() > 0, "tray.size_m must be positive");
  require(cc.size_m.minCoeff() > 0 && cc.mass_kg > 0, "cube.size_m and cube.mass_kg must be positive");

  if (cfg.ground_plane) {
    shapes.push_back(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0));
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shapes.back().get());
    ground = std::make_unique<btRigidBody>(info);
    ground->setUserIndex(kIdGround);
    ground->setFriction(0.5);
    world->addRigidBody(ground.get(), kGroupEnv, kMaskEnv);
  }

  Eigen::Isometry3d table_pose = Eigen::Isometry3d::Identity();
  table_pose.translation() << tc.centre_xy_m.x(), tc.centre_xy_m.y(), 0.5 * tc.top_z_m;
  add_rigid({GeometryType::kBox, Eigen::Vector3d(tc.size_xy_m.x(), tc.size_xy_m.y(), tc.top_z_m)}, 0,
            table_pose, kIdTable, kGroupEnv, kMaskEnv)
      ->setFriction(tc.friction);

  // kinematic tray: Bullet derives its velocity from the pose change over each step
  // (btRigidBody::saveKinematicState), which is what lets contact friction carry the cube
  tray_z = tc.top_z_m + 0.5 * tr.size_m.z();
  Eigen::Isometry3d tray_pose = Eigen::Isometry3d::Identity();
  const Eigen::Vector2d p0 = tr.motion.position_xy(0);
  tray_pose.translation() << p0.x(), p0.y(), tray_z;
  btRigidBody* tb = add_rigid({GeometryType::kBox, tr.size_m}, 0, tray_pose, kIdTray, kGroupTray, kMaskTray);
  tb->setCollisionFlags(tb->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  tb->setActivationState(DISABLE_DEACTIVATION);
  tb->setFriction(tr.friction);

  Eigen::Isometry3d cube_pose = Eigen::Isometry3d::Identity();
  cube_pose.linear() = Eigen::AngleAxisd(cc.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  cube_pose.translation() << p0.x() + cc.offset_on_tray_xy_m.x(), p0.y() + cc.offset_on_tray_xy_m.y(),
      tc.top_z_m + tr.size_m.z() + 0.5 * cc.size_m.z();
  btRigidBody* cb =
      add_rigid({GeometryType::kBox, cc.size_m}, cc.mass_kg, cube_pose, kIdCube, kGroupCube, kMaskCube);
  cb->setFriction(cc.friction);
  cb->setCollisionFlags(cb->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  cb->setActivationState(DISABLE_DEACTIVATION);  // it would fall asleep on a slow tray
  const Eigen::Vector2d v0 = tr.motion.velocity_xy(0);
  cb->setLinearVelocity(btVector3(v0.x(), v0.y(), 0));  // start moving with the tray: no slip transient
}

// clutter boxes on the table top: dynamic (mass_kg) or kinematic along their motion, like the tray
void WorldScene::add_clutter() {
  for (std::size_t i = 0; i < cfg.clutter.size(); ++i) {
    const ClutterBoxConfig& b = cfg.clutter[i];
    const std::string field = "clutter[" + std::to_string(i) + "]";
    require(b.size_m.minCoeff() > 0, field + ".size_m must be positive");
    require(b.kinematic || b.mass_kg > 0, field + ".mass_kg must be > 0 for a dynamic box");
    shapes.push_back(make_shape({GeometryType::kBox, b.size_m}));
    btCollisionShape* shape = shapes.back().get();
    const double mass = b.kinematic ? 0.0 : b.mass_kg;
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(b.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Vector2d p0 = b.motion.position_xy(0);
    pose.translation() << p0.x(), p0.y(), cfg.table.top_z_m + 0.5 * b.size_m.z();
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, inertia);
    info.m_startWorldTransform = to_bt(pose);
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(clutter_id0 + static_cast<int>(i));
    body->setFriction(b.friction);
    if (b.kinematic)
      body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    body->setActivationState(DISABLE_DEACTIVATION);
    world->addRigidBody(body.get(), kGroupClutter, kMaskClutter);
    clutter.push_back(std::move(body));
  }
}

btRigidBody* WorldScene::add_rigid(const Geometry& g, double mass, const Eigen::Isometry3d& pose, int id,
                                   int group, int mask) {
  shapes.push_back(make_shape(g));
  btCollisionShape* shape = shapes.back().get();
  btVector3 inertia(0, 0, 0);
  if (mass > 0) shape->calculateLocalInertia(mass, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape, inertia);
  info.m_startWorldTransform = to_bt(pose);
  auto body = std::make_unique<btRigidBody>(info);
  body->setUserIndex(id);
  btRigidBody* raw = body.get();
  world->addRigidBody(raw, group, mask);
  switch (id) {
    case kIdTable:
      table = std::move(body);
      break;
    case kIdTray:
      tray = std::move(body);
      break;
    case kIdCube:
      cube = std::move(body);
      break;
    default:
      ground = std::move(body);
      break;
  }
  return raw;
}

DrivenJoint WorldScene::make_joint(const std::string& joint_name) {
  DrivenJoint j;
  try {
    j.link = robot.joint_link_index(joint_name);
  } catch (const std::invalid_argument& e) {  // a URDF of another robot: bad input, named
    throw UrdfError(std::string(e.what()) + ": the simulated arm drives the RV-M2's joints " +
                    "(assets/rvm2/rvm2.urdf names them)");
  }
  const LinkSpec& l = robot.links[static_cast<size_t>(j.link)];
  if (l.joint.type != JointType::kRevolute && l.joint.type != JointType::kPrismatic &&
      l.joint.type != JointType::kContinuous)
    throw UrdfError("robot '" + robot.name + "': joint '" + joint_name +
                    "' must be revolute, continuous or prismatic to be driven");
  if (!(l.joint.velocity > 0 && l.joint.effort > 0))
    throw UrdfError("robot '" + robot.name + "': joint '" + joint_name +
                    "' needs velocity > 0 and effort > 0 in its <limit>");
  j.k = arm.bt_index[static_cast<size_t>(j.link)];
  j.limits = {l.joint.lower, l.joint.upper, l.joint.type != JointType::kContinuous, l.joint.velocity};
  j.effort = l.joint.effort;
  j.damping = l.joint.damping;
  j.friction = l.joint.friction;
  return j;
}

// the driven joints in this order: motors (and friction motors) joint by joint, the fingers' gear, the
// pads' contact settings, the initial state
void WorldScene::add_joints() {
  const RobotNames& rn = cfg.names;
  require(static_cast<int>(rn.arm_joints.size()) == kNumArmJoints,
          "names.arm_joints: expected 5 joint names, got " + std::to_string(rn.arm_joints.size()));
  for (const auto& n : rn.arm_joints) joints.push_back(make_joint(n));
  joints.push_back(make_joint(rn.finger_left_joint));
  joints.push_back(make_joint(rn.finger_right_joint));
  arm_names = rn.arm_joints;
  for (int i = 0; i < kNumArmJoints; ++i) arm_limits.push_back(joints[static_cast<size_t>(i)].limits);
  finger_names[0] = robot.links[static_cast<size_t>(joints[5].link)].name;
  finger_names[1] = robot.links[static_cast<size_t>(joints[6].link)].name;
  add_motors();
  add_finger_gear();
  add_speed_limits();
  set_pads();
  set_initial_state();
}

void WorldScene::add_motors() {
  btMultiBody* mb = arm.body.get();
  const double gain = cfg.physics.motor_position_gain;
  for (size_t i = 0; i < joints.size(); ++i) {
    DrivenJoint& j = joints[i];
    double force = j.effort;
    if (i >= 5) force = std::min(cfg.gripper.force_n, j.effort);  // bounded squeeze
    // motor: v* = gain (q_ref - q)/dt + qd_ref, clamped to the speed limit; impulse <= force dt
    auto m = std::make_unique<btMultiBodyJointMotor>(mb, j.k, 0, 0.0, force * dt);
    m->setErp(1.0);
    // the motor asks for v* = gain (q_ref - q)/dt + qd_ref, bounded to the speed limit for the arm. A
    // blocked finger's motor builds its squeeze within one step's solver iterations by about m_finger v*
    // per iteration, so at v* = v_max (0.6 N per iteration) 50 iterations give 22 of 30 N; the fingers get
    // the largest v* their reference can ask for instead, (1 + 10 gain) v_max (the anti-windup band of
    // World::step()), which reaches 30 N in about 20. Free-moving jaws still follow the rate-limited
    // reference.
    m->setRhsClamp(i >= 5 ? (1.0 + kWindupSteps * gain) * j.limits.max_speed : j.limits.max_speed);
    m->setPositionTarget(0, gain);
    m->setVelocityTarget(0, 1.0);
    j.motor = m.get();
    world->addMultiBodyConstraint(m.get());
    constraints.push_back(std::move(m));
    if (j.friction > 0) {
      // Coulomb friction as a zero-velocity motor whose impulse is bounded by friction * dt (implicit,
      // so it cannot make a light joint oscillate the way an explicit -f sign(qd) torque would)
      auto f = std::make_unique<btMultiBodyJointMotor>(mb, j.k, 0, 0.0, j.friction * dt);
      f->setPositionTarget(0, 0);
      f->setVelocityTarget(0, 1.0);
      j.friction_motor = f.get();
      world->addMultiBodyConstraint(f.get());
      constraints.push_back(std::move(f));
    }
  }
}

// fingers: q_left = q_right. The gear row is qd_A + ratio qd_B = 0; both joint coordinates measure the
// inner face's distance from the hand axis (their URDF axes are mirrored), so the ratio is -1.
void WorldScene::add_finger_gear() {
  btMultiBody* mb = arm.body.get();
  auto g = std::make_unique<btMultiBodyGearConstraint>(mb, joints[5].k, mb, joints[6].k, btVector3(0, 0, 0),
                                                       btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
                                                       btMatrix3x3::getIdentity());
  g->setGearRatio(-1);
  g->setErp(kGearErp);
  g->setMaxAppliedImpulse(kGearMaxForceN * dt);
  gear = g.get();
  world->addMultiBodyConstraint(g.get());
  constraints.push_back(std::move(g));
}

// arm joints: a speed stop each at the Table 1 speed plus kSpeedStopMargin (joint_speed_limit.h), solved
// by the solver. The motors' rhs clamp only bounds the speed they ask for; a motor at its effort bound
// holds nothing, and under random actions its joint was measured at up to 3x its speed (docs/sim.md).
// The fingers keep their motors' wider clamp.
void WorldScene::add_speed_limits() {
  for (int i = 0; i < kNumArmJoints; ++i) {
    const DrivenJoint& j = joints[static_cast<size_t>(i)];
    speed_limits.push_back(
        std::make_unique<JointSpeedLimit>(arm.body.get(), j.k, (1 + kSpeedStopMargin) * j.limits.max_speed));
    solver->add_stop(speed_limits.back().get());
  }
}

// pads: the grasp settings of docs/design.md §5
void WorldScene::set_pads() {
  for (int f : {5, 6}) {
    btMultiBodyLinkCollider* c = arm.collider[static_cast<size_t>(joints[static_cast<size_t>(f)].link)];
    if (!c) continue;
    const GripperConfig& g = cfg.gripper;
    c->setFriction(g.pad_friction);
    c->setSpinningFriction(g.pad_spinning_friction);
    if (g.pad_contact_stiffness > 0)
      c->setContactStiffnessAndDamping(g.pad_contact_stiffness, g.pad_contact_damping);
    c->setCollisionFlags(c->getCollisionFlags() | btCollisionObject::CF_HAS_FRICTION_ANCHOR);
  }
}

// the arm at initial_q (clamped to the limits), the jaws at the initial opening, at rest
void WorldScene::set_initial_state() {
  btMultiBody* mb = arm.body.get();
  require(static_cast<int>(cfg.initial_q.size()) == kNumArmJoints,
          "initial_q: expected 5 joint values, got " + std::to_string(cfg.initial_q.size()));
  for (int i = 0; i < kNumArmJoints; ++i) {
    DrivenJoint& j = joints[static_cast<size_t>(i)];
    double q = cfg.initial_q[static_cast<size_t>(i)];
    if (j.limits.limited) q = std::clamp(q, j.limits.lower, j.limits.upper);
    mb->setJointPos(j.k, q);
    mb->setJointVel(j.k, 0);
    j.ref.reset(q);
  }
  const double half =
      std::clamp(0.5 * cfg.gripper.initial_opening_m, joints[5].limits.lower, joints[5].limits.upper);
  for (int f : {5, 6}) {
    DrivenJoint& j = joints[static_cast<size_t>(f)];
    mb->setJointPos(j.k, half);
    mb->setJointVel(j.k, 0);
    j.ref.reset(half);
  }
  refresh_kinematics();
}

void WorldScene::refresh_kinematics() {
  btAlignedObjectArray<btQuaternion> q;
  btAlignedObjectArray<btVector3> m;
  arm.body->forwardKinematics(q, m);
  arm.body->updateCollisionObjectWorldTransforms(q, m);
}

}  // namespace vsgrasp::sim
