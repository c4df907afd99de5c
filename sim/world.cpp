#include "sim/world.h"

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/multibody_builder.h"

namespace vsgrasp::sim {
namespace {

// collision groups (own bits; every object is added with an explicit group and mask)
constexpr int kGroupEnv = 1;        // ground, table
constexpr int kGroupTray = 2;       // kinematic tray
constexpr int kGroupRobotBase = 4;  // the fixed base column
constexpr int kGroupRobot = 8;      // moving links
constexpr int kGroupCube = 16;
constexpr int kMaskEnv = kGroupRobot | kGroupCube;
constexpr int kMaskTray = kGroupRobot | kGroupCube;
constexpr int kMaskRobotBase = kGroupCube;
constexpr int kMaskRobot = kGroupEnv | kGroupTray | kGroupCube;
constexpr int kMaskCube = kGroupEnv | kGroupTray | kGroupRobot | kGroupRobotBase;

// user indices of the scene bodies; robot links use kRobotOffset + link index
constexpr int kIdGround = 0, kIdTable = 1, kIdTray = 2, kIdCube = 3, kRobotOffset = 4;

// gear coupling of the fingers: impulse bound [N s per step, times 1/dt = N] and position correction
constexpr double kGearMaxForceN = 200.0;
constexpr double kGearErp = 0.2;

// anti-windup: the reference stays within this many steps at the speed limit of the measured position
constexpr double kWindupSteps = 10.0;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("sim::World: " + what);
}

void check_size(const Eigen::VectorXd& v, const char* what) {
  if (v.size() != World::kNumArmJoints) {
    throw std::invalid_argument(std::string("sim::World::") + what + ": expected " +
                                std::to_string(World::kNumArmJoints) + " joint values, got " +
                                std::to_string(v.size()));
  }
}

// One actuated joint: Bullet link index, limits, URDF dynamics, motors, reference.
struct Joint {
  int link = -1;  // RobotModel index
  int k = -1;     // Bullet link index
  JointLimits limits;
  double effort = 0, damping = 0, friction = 0;
  btMultiBodyJointMotor* motor = nullptr;           // drives the reference
  btMultiBodyJointMotor* friction_motor = nullptr;  // Coulomb friction (zero-velocity, bounded)
  JointReference ref;
};

}  // namespace

ContactSummary summarize(const std::vector<Contact>& contacts, double max_distance_m) {
  ContactSummary s;
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero(), plain = Eigen::Vector3d::Zero();
  for (const Contact& c : contacts) {
    if (c.distance_m > max_distance_m) continue;
    ++s.points;
    s.normal_force_n += c.normal_force_n;
    weighted += c.normal_force_n * c.normal_on_b;
    plain += c.normal_on_b;
    s.min_distance_m = std::min(s.min_distance_m, c.distance_m);
  }
  if (s.points > 0) {
    const Eigen::Vector3d n = weighted.norm() > 1e-12 ? weighted : plain;
    if (n.norm() > 1e-12) s.normal_on_b = n.normalized();
  }
  return s;
}

struct World::Impl {
  WorldConfig cfg;
  RobotModel robot;
  double dt = 0;
  double t = 0;
  std::int64_t steps = 0;
  bool diverged = false;

  // Bullet infrastructure (destroyed last, after the objects are removed)
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btRigidBody> ground, table, tray, cube;
  BuiltMultiBody arm;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;  // motors, gear

  std::vector<std::string> names;  // by user index
  std::vector<Joint> joints;       // 5 arm joints, then left and right finger
  std::vector<std::string> arm_names;
  std::vector<JointLimits> arm_limits;
  std::string finger_names[2];
  double tray_z = 0;
  btVector3 cube_force{0, 0, 0};  // external force on the cube [N] (diagnostics)
  btMultiBodyConstraint* gear = nullptr;
  // step of the last position target of the arm and of the gripper (-1: none since the start/teleport)
  std::int64_t arm_command_step = -1, gripper_command_step = -1;
  // steps over which a new position target is interpolated: those since the previous one, bounded
  int interval_steps(std::int64_t& last) {
    const double max_s = cfg.physics.max_interpolation_s;
    const auto cap = static_cast<std::int64_t>(std::floor(max_s / dt + 1e-9));
    const std::int64_t n =
        last < 0 ? 1 : std::clamp<std::int64_t>(steps - last, 1, std::max<std::int64_t>(1, cap));
    last = steps;
    return static_cast<int>(n);
  }

  Impl(const WorldConfig& c, const RobotModel& r) : cfg(c), robot(r) {}
  ~Impl();

  void build();
  void add_scene();
  void add_joints();
  btRigidBody* add_rigid(const Geometry& g, double mass, const Eigen::Isometry3d& pose, int id, int group,
                         int mask);
  Joint make_joint(const std::string& joint_name);
  void place_tray(double time);
  void check_divergence();
  Eigen::Isometry3d link_pose(int link) const {
    return com_pose(*arm.body, arm.bt_index[static_cast<size_t>(link)]) *
           arm.com_T_link[static_cast<size_t>(link)];
  }
  const std::string& name_of(const btCollisionObject* o) const {
    return names.at(static_cast<size_t>(o->getUserIndex()));
  }
  void refresh_kinematics() {
    btAlignedObjectArray<btQuaternion> q;
    btAlignedObjectArray<btVector3> m;
    arm.body->forwardKinematics(q, m);
    arm.body->updateCollisionObjectWorldTransforms(q, m);
  }
};

World::Impl::~Impl() {
  if (!world) return;
  for (auto& c : constraints) world->removeMultiBodyConstraint(c.get());
  remove_multibody(arm, *world);
  for (btRigidBody* b : {cube.get(), tray.get(), table.get(), ground.get()}) {
    if (b) world->removeRigidBody(b);
  }
  world.reset();
}

btRigidBody* World::Impl::add_rigid(const Geometry& g, double mass, const Eigen::Isometry3d& pose, int id,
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

void World::Impl::build() {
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
  solver = std::make_unique<btMultiBodyConstraintSolver>();
  world = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher.get(), broadphase.get(), solver.get(),
                                                     collision_config.get());
  world->setGravity(btVector3(0, 0, -ph.gravity_mps2));
  world->getSolverInfo().m_numIterations = ph.solver_iterations;

  names = {kGroundName, kTableName, kTrayName, kCubeName};
  for (const auto& l : robot.links) names.push_back(l.name);

  add_scene();
  arm = build_multibody(robot, Eigen::Isometry3d::Identity(), *world,
                        {kGroupRobotBase, kMaskRobotBase, kGroupRobot, kMaskRobot}, kRobotOffset);
  add_joints();
}

void World::Impl::add_scene() {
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

Joint World::Impl::make_joint(const std::string& joint_name) {
  Joint j;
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

void World::Impl::add_joints() {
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

  btMultiBody* mb = arm.body.get();
  const double gain = cfg.physics.motor_position_gain;
  for (size_t i = 0; i < joints.size(); ++i) {
    Joint& j = joints[i];
    double force = j.effort;
    if (i >= 5) force = std::min(cfg.gripper.force_n, j.effort);  // bounded squeeze
    // motor: v* = gain (q_ref - q)/dt + qd_ref, clamped to the speed limit; impulse <= force dt
    auto m = std::make_unique<btMultiBodyJointMotor>(mb, j.k, 0, 0.0, force * dt);
    m->setErp(1.0);
    // the motor asks for v* = gain (q_ref - q)/dt + qd_ref, bounded to the speed limit for the arm. A
    // blocked finger's motor builds its squeeze within one step's solver iterations by about m_finger v*
    // per iteration, so at v* = v_max (0.6 N per iteration) 50 iterations give 22 of 30 N; the fingers get
    // the largest v* their reference can ask for instead, (1 + 10 gain) v_max (the anti-windup band of
    // step()), which reaches 30 N in about 20. Free-moving jaws still follow the rate-limited reference.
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

  // fingers: q_left = q_right. The gear row is qd_A + ratio qd_B = 0; both joint coordinates measure the
  // inner face's distance from the hand axis (their URDF axes are mirrored), so the ratio is -1.
  auto gear = std::make_unique<btMultiBodyGearConstraint>(
      mb, joints[5].k, mb, joints[6].k, btVector3(0, 0, 0), btVector3(0, 0, 0), btMatrix3x3::getIdentity(),
      btMatrix3x3::getIdentity());
  gear->setGearRatio(-1);
  gear->setErp(kGearErp);
  gear->setMaxAppliedImpulse(kGearMaxForceN * dt);
  this->gear = gear.get();
  world->addMultiBodyConstraint(gear.get());
  constraints.push_back(std::move(gear));

  // pads: the grasp settings of docs/design.md §5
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

  // initial state
  require(static_cast<int>(cfg.initial_q.size()) == kNumArmJoints,
          "initial_q: expected 5 joint values, got " + std::to_string(cfg.initial_q.size()));
  for (int i = 0; i < kNumArmJoints; ++i) {
    Joint& j = joints[static_cast<size_t>(i)];
    double q = cfg.initial_q[static_cast<size_t>(i)];
    if (j.limits.limited) q = std::clamp(q, j.limits.lower, j.limits.upper);
    mb->setJointPos(j.k, q);
    mb->setJointVel(j.k, 0);
    j.ref.reset(q);
  }
  const double half =
      std::clamp(0.5 * cfg.gripper.initial_opening_m, joints[5].limits.lower, joints[5].limits.upper);
  for (int f : {5, 6}) {
    Joint& j = joints[static_cast<size_t>(f)];
    mb->setJointPos(j.k, half);
    mb->setJointVel(j.k, 0);
    j.ref.reset(half);
  }
  refresh_kinematics();
}

void World::Impl::place_tray(double time) {
  const Eigen::Vector2d p = cfg.tray.motion.position_xy(time);
  btTransform tf = tray->getWorldTransform();
  tf.setOrigin(btVector3(p.x(), p.y(), tray_z));
  tray->setWorldTransform(tf);
}

void World::Impl::check_divergence() {
  const btMultiBody& mb = *arm.body;
  const double lim = cfg.physics.divergence_speed;
  for (const Joint& j : joints) {
    const double q = mb.getJointPos(j.k), v = mb.getJointVel(j.k);
    if (!std::isfinite(q) || !std::isfinite(v) || std::abs(v) > lim) diverged = true;
  }
  const btVector3& p = cube->getWorldTransform().getOrigin();
  const btVector3& v = cube->getLinearVelocity();
  if (!std::isfinite(p.x() + p.y() + p.z()) || !std::isfinite(v.length()) || v.length() > lim)
    diverged = true;
}

// --- World ------------------------------------------------------------------------------------

World::World(const WorldConfig& config)
    : World(config, load_urdf(config.urdf_path.empty() ? default_urdf_path() : config.urdf_path)) {}

World::World(const WorldConfig& config, const RobotModel& robot)
    : impl_(std::make_unique<Impl>(config, robot)) {
  impl_->build();
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::step() {
  Impl& w = *impl_;
  btMultiBody& mb = *w.arm.body;
  // tray: pose at t + dt; Bullet turns the displacement into the tray's velocity for this step
  w.place_tray(w.t + w.dt);
  // joints: advance the references, set the motors, apply viscous damping -b qd
  mb.clearForcesAndTorques();
  const double gain = w.cfg.physics.motor_position_gain;
  const double taper = w.cfg.physics.limit_taper_per_s;
  for (Joint& j : w.joints) {
    const double q = mb.getJointPos(j.k);
    j.ref.advance(j.limits, q, w.dt, taper, kWindupSteps * j.limits.max_speed * w.dt);
    j.motor->setPositionTarget(j.ref.q_ref(), gain);
    j.motor->setVelocityTarget(j.ref.qd_ref(), 1.0);
    if (j.damping > 0) mb.addJointTorque(j.k, -j.damping * mb.getJointVel(j.k));
  }
  if (!w.cube_force.isZero()) w.cube->applyCentralForce(w.cube_force);
  w.world->stepSimulation(w.dt, 0, w.dt);
  w.t = static_cast<double>(++w.steps) * w.dt;
  w.check_divergence();
}

void World::step(int n) {
  for (int i = 0; i < n; ++i) step();
}

double World::time_s() const { return impl_->t; }
std::int64_t World::step_count() const { return impl_->steps; }
double World::dt_s() const { return impl_->dt; }
bool World::diverged() const { return impl_->diverged; }

const std::vector<std::string>& World::arm_joint_names() const { return impl_->arm_names; }
const std::vector<JointLimits>& World::arm_limits() const { return impl_->arm_limits; }

Eigen::VectorXd World::joint_positions() const {
  Eigen::VectorXd q(kNumArmJoints);
  for (int i = 0; i < kNumArmJoints; ++i)
    q[i] = impl_->arm.body->getJointPos(impl_->joints[static_cast<size_t>(i)].k);
  return q;
}

Eigen::VectorXd World::joint_velocities() const {
  Eigen::VectorXd v(kNumArmJoints);
  for (int i = 0; i < kNumArmJoints; ++i)
    v[i] = impl_->arm.body->getJointVel(impl_->joints[static_cast<size_t>(i)].k);
  return v;
}

Eigen::VectorXd World::joint_references() const {
  Eigen::VectorXd q(kNumArmJoints);
  for (int i = 0; i < kNumArmJoints; ++i) q[i] = impl_->joints[static_cast<size_t>(i)].ref.q_ref();
  return q;
}

void World::set_position_targets(const Eigen::VectorXd& q) {
  check_size(q, "set_position_targets");
  const int n = impl_->interval_steps(impl_->arm_command_step);
  for (int i = 0; i < kNumArmJoints; ++i) impl_->joints[static_cast<size_t>(i)].ref.command_position(q[i], n);
}

void World::set_velocity_targets(const Eigen::VectorXd& qd) {
  check_size(qd, "set_velocity_targets");
  impl_->arm_command_step = impl_->steps;  // the command period, should a position target follow
  for (int i = 0; i < kNumArmJoints; ++i) impl_->joints[static_cast<size_t>(i)].ref.command_velocity(qd[i]);
}

void World::set_joint_positions(const Eigen::VectorXd& q) {
  check_size(q, "set_joint_positions");
  btMultiBody& mb = *impl_->arm.body;
  for (int i = 0; i < kNumArmJoints; ++i) {
    Joint& j = impl_->joints[static_cast<size_t>(i)];
    const double qi = j.limits.limited ? std::clamp(q[i], j.limits.lower, j.limits.upper) : q[i];
    mb.setJointPos(j.k, qi);
    mb.setJointVel(j.k, 0);
    j.ref.reset(qi);
  }
  impl_->arm_command_step = -1;
  impl_->refresh_kinematics();
}

void World::set_gripper_target(double opening_m) {
  const int n = impl_->interval_steps(impl_->gripper_command_step);
  for (int f : {5, 6}) impl_->joints[static_cast<size_t>(f)].ref.command_position(0.5 * opening_m, n);
}
void World::open_gripper() { set_gripper_target(gripper_max_opening_m()); }
void World::close_gripper() { set_gripper_target(0.0); }

double World::gripper_opening_m() const {
  const btMultiBody& mb = *impl_->arm.body;
  return mb.getJointPos(impl_->joints[5].k) + mb.getJointPos(impl_->joints[6].k);
}

double World::gripper_max_opening_m() const {
  return impl_->joints[5].limits.upper + impl_->joints[6].limits.upper;
}

void World::set_gripper_opening(double opening_m) {
  btMultiBody& mb = *impl_->arm.body;
  for (int f : {5, 6}) {
    Joint& j = impl_->joints[static_cast<size_t>(f)];
    const double h = std::clamp(0.5 * opening_m, j.limits.lower, j.limits.upper);
    mb.setJointPos(j.k, h);
    mb.setJointVel(j.k, 0);
    j.ref.reset(h);
  }
  impl_->gripper_command_step = -1;
  impl_->refresh_kinematics();
}

const std::string& World::finger_link_name(Finger f) const {
  return impl_->finger_names[f == Finger::kLeft ? 0 : 1];
}

Eigen::Isometry3d World::cube_pose() const { return to_eigen(impl_->cube->getWorldTransform()); }
Eigen::Vector3d World::cube_linear_velocity() const { return to_eigen(impl_->cube->getLinearVelocity()); }
Eigen::Vector3d World::cube_angular_velocity() const { return to_eigen(impl_->cube->getAngularVelocity()); }
bool World::cube_awake() const {
  const int s = impl_->cube->getActivationState();
  return s == ACTIVE_TAG || s == DISABLE_DEACTIVATION;
}

void World::set_cube_state(const Eigen::Isometry3d& world_T_cube, const Eigen::Vector3d& linear_mps,
                           const Eigen::Vector3d& angular_radps) {
  btRigidBody& c = *impl_->cube;
  c.setWorldTransform(to_bt(world_T_cube));
  c.setInterpolationWorldTransform(c.getWorldTransform());
  c.setLinearVelocity(to_bt(linear_mps));
  c.setAngularVelocity(to_bt(angular_radps));
  c.setInterpolationLinearVelocity(c.getLinearVelocity());
  c.setInterpolationAngularVelocity(c.getAngularVelocity());
}

Eigen::Isometry3d World::tray_pose() const { return to_eigen(impl_->tray->getWorldTransform()); }
Eigen::Vector3d World::tray_velocity() const {
  const Eigen::Vector2d v = impl_->cfg.tray.motion.velocity_xy(impl_->t);
  return Eigen::Vector3d(v.x(), v.y(), 0);
}
double World::tray_top_z_m() const { return impl_->cfg.table.top_z_m + impl_->cfg.tray.size_m.z(); }

Eigen::Isometry3d World::frame_pose(const std::string& name) const {
  return impl_->link_pose(impl_->robot.link_index(name));
}

std::vector<Contact> World::contacts() const {
  std::vector<Contact> out;
  btCollisionDispatcher& d = *impl_->dispatcher;
  const double inv_dt = 1.0 / impl_->dt;
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    for (int i = 0; i < pm->getNumContacts(); ++i) {
      const btManifoldPoint& p = pm->getContactPoint(i);
      Contact c;
      c.body_a = impl_->name_of(pm->getBody0());
      c.body_b = impl_->name_of(pm->getBody1());
      c.normal_force_n = p.getAppliedImpulse() * inv_dt;
      c.normal_on_b = to_eigen(p.m_normalWorldOnB);
      c.distance_m = p.getDistance();
      c.point_on_a_m = to_eigen(p.getPositionWorldOnA());
      c.point_on_b_m = to_eigen(p.getPositionWorldOnB());
      c.friction_force_n = to_eigen(p.m_lateralFrictionDir1 * p.m_appliedImpulseLateral1 +
                                    p.m_lateralFrictionDir2 * p.m_appliedImpulseLateral2) *
                           inv_dt;
      c.friction_dir1 = to_eigen(p.m_lateralFrictionDir1);
      c.friction_coefficient = p.m_combinedFriction;
      out.push_back(std::move(c));
    }
  }
  return out;
}

std::vector<Contact> World::contacts_between(const std::string& a, const std::string& b) const {
  std::vector<Contact> out;
  for (Contact& c : contacts()) {
    if (c.body_a == a && c.body_b == b) {
      out.push_back(std::move(c));
    } else if (c.body_a == b && c.body_b == a) {
      std::swap(c.body_a, c.body_b);
      std::swap(c.point_on_a_m, c.point_on_b_m);
      c.normal_on_b = -c.normal_on_b;
      c.friction_force_n = -c.friction_force_n;  // now the force on the new A
      out.push_back(std::move(c));
    }
  }
  return out;
}

std::vector<Contact> World::cube_finger_contacts(Finger f) const {
  return contacts_between(kCubeName, finger_link_name(f));
}

std::vector<Contact> World::cube_support_contacts() const {
  std::vector<Contact> out;
  for (const char* s : {kTrayName, kTableName, kGroundName}) {
    auto c = contacts_between(kCubeName, s);
    out.insert(out.end(), c.begin(), c.end());
  }
  return out;
}

SolverSettings World::solver_settings() const {
  const btContactSolverInfo& i = impl_->world->getSolverInfo();
  SolverSettings s;
  s.iterations = i.m_numIterations;
  s.erp = i.m_erp;
  s.erp2 = i.m_erp2;
  s.friction_erp = i.m_frictionERP;
  s.global_cfm = i.m_globalCfm;
  s.friction_cfm = i.m_frictionCFM;
  s.split_impulse = i.m_splitImpulse != 0;
  s.split_impulse_threshold_m = i.m_splitImpulsePenetrationThreshold;
  s.warmstarting = (i.m_solverMode & SOLVER_USE_WARMSTARTING) != 0;
  s.articulated_warmstarting = (i.m_solverMode & SOLVER_USE_ARTICULATED_WARMSTARTING) != 0;
  s.warmstarting_factor = i.m_warmstartingFactor;
  s.articulated_warmstarting_factor = i.m_articulatedWarmstartingFactor;
  s.two_friction_directions = (i.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS) != 0;
  s.cone_friction =
      s.two_friction_directions && (i.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION) == 0;
  s.solver_mode = i.m_solverMode;
  return s;
}

GripperDrive World::gripper_drive() const {
  const Impl& w = *impl_;
  btMultiBody& mb = *w.arm.body;
  const double inv_dt = 1.0 / w.dt;
  GripperDrive d;
  for (int f = 0; f < 2; ++f) {
    const Joint& j = w.joints[static_cast<size_t>(5 + f)];
    d.motor_force_n[f] = j.motor->getAppliedImpulse(0) * inv_dt;
    d.damping_force_n[f] = -j.damping * mb.getJointVel(j.k);
    const double q = mb.getJointPos(j.k);
    for (const auto& lim : w.arm.limits) {
      if (lim->getLinkA() != j.k) continue;
      // row 0 pushes the joint up from its lower bound, row 1 down from its upper bound; a row is only
      // solved while the joint is at or beyond that bound
      if (q <= j.limits.lower) d.limit_force_n[f] += lim->getAppliedImpulse(0) * inv_dt;
      if (q >= j.limits.upper) d.limit_force_n[f] -= lim->getAppliedImpulse(1) * inv_dt;
    }
  }
  if (w.gear) {
    const double g = w.gear->getAppliedImpulse(0) * inv_dt;  // row: qd_left - qd_right
    d.gear_force_n[0] = g;
    d.gear_force_n[1] = -g;
  }
  return d;
}

void World::set_cube_external_force(const Eigen::Vector3d& force_n) { impl_->cube_force = to_bt(force_n); }

render::Scene World::visual_scene() const {
  const Impl& w = *impl_;
  render::Scene scene;
  for (size_t i = 0; i < w.robot.links.size(); ++i) {
    const LinkSpec& l = w.robot.links[i];
    if (l.visuals.empty()) continue;
    const Eigen::Isometry3d world_T_link = w.link_pose(static_cast<int>(i));
    for (const VisualShape& v : l.visuals) {
      if (v.geometry.type == GeometryType::kSphere) continue;  // render::Shape has no sphere
      render::Primitive p;
      p.name = l.name;
      p.shape = v.geometry.type == GeometryType::kBox ? render::Shape::kBox : render::Shape::kCylinder;
      p.size_m = v.geometry.size_m;
      p.world_T_shape = world_T_link * v.link_T_shape;
      p.rgb = v.rgba.head<3>();
      scene.primitives.push_back(std::move(p));
    }
  }
  auto box = [&](const char* name, const Eigen::Vector3d& size, const Eigen::Isometry3d& pose,
                 const Eigen::Vector3f& rgb) {
    render::Primitive p;
    p.name = name;
    p.shape = render::Shape::kBox;
    p.size_m = size;
    p.world_T_shape = pose;
    p.rgb = rgb;
    scene.primitives.push_back(p);
  };
  const TableConfig& tc = w.cfg.table;
  box(kTableName, Eigen::Vector3d(tc.size_xy_m.x(), tc.size_xy_m.y(), tc.top_z_m),
      to_eigen(w.table->getWorldTransform()), tc.rgb);
  box(kTrayName, w.cfg.tray.size_m, tray_pose(), w.cfg.tray.rgb);
  box(kCubeName, w.cfg.cube.size_m, cube_pose(), w.cfg.cube.rgb);
  scene.primitives.back().has_top_rgb = true;
  scene.primitives.back().top_rgb = w.cfg.cube.top_rgb;
  return scene;
}

const RobotModel& World::robot() const { return impl_->robot; }
const WorldConfig& World::config() const { return impl_->cfg; }

}  // namespace vsgrasp::sim
