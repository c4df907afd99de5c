#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/world_builder.h"

namespace vsgrasp::sim {
namespace {

void check_size(const Eigen::VectorXd& v, const char* what) {
  if (v.size() != World::kNumArmJoints) {
    throw std::invalid_argument(std::string("sim::World::") + what + ": expected " +
                                std::to_string(World::kNumArmJoints) + " joint values, got " +
                                std::to_string(v.size()));
  }
}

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

// The built scene (world_builder.h) and the stepping state.
struct World::Impl : WorldScene {
  double t = 0;
  std::int64_t steps = 0;
  bool diverged = false;
  btVector3 cube_force{0, 0, 0};  // external force on the cube [N] (diagnostics)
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

  using WorldScene::WorldScene;

  void place_tray(double time);
  void place_clutter(double time);
  void check_divergence();
  Eigen::Isometry3d link_pose(int link) const {
    return com_pose(*arm.body, arm.bt_index[static_cast<size_t>(link)]) *
           arm.com_T_link[static_cast<size_t>(link)];
  }
  const std::string& name_of(const btCollisionObject* o) const {
    return names.at(static_cast<size_t>(o->getUserIndex()));
  }
};

void World::Impl::place_tray(double time) {
  const Eigen::Vector2d p = cfg.tray.motion.position_xy(time);
  btTransform tf = tray->getWorldTransform();
  tf.setOrigin(btVector3(p.x(), p.y(), tray_z));
  tray->setWorldTransform(tf);
}

void World::Impl::place_clutter(double time) {
  for (std::size_t i = 0; i < clutter.size(); ++i) {
    const ClutterBoxConfig& b = cfg.clutter[i];
    if (!b.kinematic) continue;
    const Eigen::Vector2d p = b.motion.position_xy(time);
    btTransform tf = clutter[i]->getWorldTransform();
    tf.setOrigin(btVector3(p.x(), p.y(), tf.getOrigin().z()));
    clutter[i]->setWorldTransform(tf);
  }
}

void World::Impl::check_divergence() {
  const btMultiBody& mb = *arm.body;
  const double lim = cfg.physics.divergence_speed;
  for (const DrivenJoint& j : joints) {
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
  w.place_clutter(w.t + w.dt);
  // joints: advance the references, set the motors, apply viscous damping -b qd
  mb.clearForcesAndTorques();
  const double gain = w.cfg.physics.motor_position_gain;
  const double taper = w.cfg.physics.limit_taper_per_s;
  for (DrivenJoint& j : w.joints) {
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
    DrivenJoint& j = impl_->joints[static_cast<size_t>(i)];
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
    DrivenJoint& j = impl_->joints[static_cast<size_t>(f)];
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
std::size_t World::clutter_count() const { return impl_->clutter.size(); }
Eigen::Isometry3d World::clutter_pose(std::size_t index) const {
  return to_eigen(impl_->clutter.at(index)->getWorldTransform());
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
    const DrivenJoint& j = w.joints[static_cast<size_t>(5 + f)];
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
  for (std::size_t i = 0; i < w.clutter.size(); ++i) {
    const std::string name = clutter_name(i);
    box(name.c_str(), w.cfg.clutter[i].size_m, clutter_pose(i), w.cfg.clutter[i].rgb);
    scene.primitives.back().has_top_rgb = true;
    scene.primitives.back().top_rgb = w.cfg.clutter[i].top_rgb;
  }
  return scene;
}

const RobotModel& World::robot() const { return impl_->robot; }
const WorldConfig& World::config() const { return impl_->cfg; }

}  // namespace vsgrasp::sim
