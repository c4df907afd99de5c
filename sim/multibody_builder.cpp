#include "sim/multibody_builder.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace vsgrasp::sim {
namespace {

btQuaternion to_bt_quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

// Bullet wants a diagonal inertia in the COM frame: rotate the COM frame onto the principal axes when
// the URDF inertia has products of inertia (it keeps link_T_com when already diagonal).
struct MassFrame {
  double mass = 0;
  Eigen::Vector3d diag = Eigen::Vector3d::Zero();
  Eigen::Isometry3d link_T_com = Eigen::Isometry3d::Identity();
};

MassFrame mass_frame(const LinkSpec& l) {
  MassFrame m;
  if (!l.inertial) return m;
  m.mass = l.inertial->mass_kg;
  m.link_T_com = l.inertial->link_T_com;
  const Eigen::Matrix3d& I = l.inertial->inertia_kgm2;
  const double off = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2));
  if (off <= 1e-12 * I.trace()) {
    m.diag = I.diagonal();
    return m;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  Eigen::Matrix3d v = es.eigenvectors();
  if (v.determinant() < 0) v.col(2) = -v.col(2);
  m.diag = es.eigenvalues();
  m.link_T_com.linear() = m.link_T_com.linear() * v;
  return m;
}

bool is_identity(const Eigen::Isometry3d& t) {
  return t.translation().norm() < 1e-12 && (t.linear() - Eigen::Matrix3d::Identity()).norm() < 1e-12;
}

// Bodies: links with an inertial (and the root); the rest are frames carried by their nearest body.
// Fills out.bt_index and out.com_T_link; returns each link's mass frame and, in num_bt_links, the
// multibody's link count.
std::vector<MassFrame> assign_bodies(const RobotModel& model, BuiltMultiBody& out, int& num_bt_links) {
  const size_t n = model.links.size();
  std::vector<MassFrame> mf(n);
  num_bt_links = 0;
  for (size_t i = 0; i < n; ++i) {
    const LinkSpec& l = model.links[i];
    mf[i] = mass_frame(l);
    if (i == 0) {
      out.bt_index[i] = -1;
      out.com_T_link[i] = mf[i].link_T_com.inverse();
    } else if (!l.is_frame()) {
      out.bt_index[i] = num_bt_links++;
      out.com_T_link[i] = mf[i].link_T_com.inverse();
    } else {
      // frame: carried by its parent's body; com_T_link = com_T_parent * parent_T_frame
      const auto p = static_cast<size_t>(l.parent);
      out.bt_index[i] = out.bt_index[p];
      out.com_T_link[i] = out.com_T_link[p] * l.joint.parent_T_joint;
    }
  }
  return mf;
}

// The joint of every body but the root, in the COM frames (docs/design.md §5): A = T_pi^-1 T_pj (parent
// COM -> joint frame), B = T_ci^-1 (child link frame -> child COM).
void setup_joints(const RobotModel& model, const std::vector<MassFrame>& mf, const BuiltMultiBody& out,
                  btMultiBody& mb) {
  for (size_t i = 1; i < model.links.size(); ++i) {
    const LinkSpec& l = model.links[i];
    if (l.is_frame()) continue;
    const auto p = static_cast<size_t>(l.parent);
    const Eigen::Isometry3d A = mf[p].link_T_com.inverse() * l.joint.parent_T_joint;
    const Eigen::Isometry3d B = mf[i].link_T_com.inverse();
    const btQuaternion rot_parent_to_this = to_bt_quat(B.linear() * A.linear().transpose());
    const btVector3 parent_com_to_pivot = to_bt(Eigen::Vector3d(A.translation()));
    const btVector3 pivot_to_com = to_bt(Eigen::Vector3d(-B.translation()));
    const btVector3 axis = to_bt(Eigen::Vector3d(B.linear() * l.joint.axis));
    const int k = out.bt_index[i];
    const int parent_k = out.bt_index[p];
    const btVector3 inertia = to_bt(mf[i].diag);
    switch (l.joint.type) {
      case JointType::kRevolute:
      case JointType::kContinuous:
        mb.setupRevolute(k, mf[i].mass, inertia, parent_k, rot_parent_to_this, axis, parent_com_to_pivot,
                         pivot_to_com, /*disableParentCollision=*/true);
        break;
      case JointType::kPrismatic:
        mb.setupPrismatic(k, mf[i].mass, inertia, parent_k, rot_parent_to_this, axis, parent_com_to_pivot,
                          pivot_to_com, /*disableParentCollision=*/true);
        break;
      case JointType::kFixed:
        mb.setupFixed(k, mf[i].mass, inertia, parent_k, rot_parent_to_this, parent_com_to_pivot,
                      pivot_to_com);
        break;
    }
  }
}

// A body's collision shape in its COM frame: one primitive directly when it sits at the COM, otherwise
// a compound. The shapes go to out.shapes.
btCollisionShape* body_shape(const LinkSpec& l, const Eigen::Isometry3d& com_T_link, BuiltMultiBody& out) {
  if (l.collisions.size() == 1 && is_identity(com_T_link * l.collisions[0].link_T_shape)) {
    out.shapes.push_back(make_shape(l.collisions[0].geometry));
    return out.shapes.back().get();
  }
  auto compound = std::make_unique<btCompoundShape>();
  for (const auto& c : l.collisions) {
    out.shapes.push_back(make_shape(c.geometry));
    compound->addChildShape(to_bt(com_T_link * c.link_T_shape), out.shapes.back().get());
  }
  btCollisionShape* shape = compound.get();
  out.shapes.push_back(std::move(compound));
  return shape;
}

// Colliders of the bodies with <collision> shapes, in the world with the base's or the links' filter;
// collider user index = link index + user_index_offset.
void add_colliders(const RobotModel& model, btMultiBodyDynamicsWorld& world, const CollisionFilter& filter,
                   int user_index_offset, btMultiBody& mb, BuiltMultiBody& out) {
  for (size_t i = 0; i < model.links.size(); ++i) {
    const LinkSpec& l = model.links[i];
    if (l.is_frame() && i != 0) continue;
    if (l.collisions.empty()) continue;
    btCollisionShape* shape = body_shape(l, out.com_T_link[i], out);
    const int k = out.bt_index[i];
    auto col = std::make_unique<btMultiBodyLinkCollider>(&mb, k);
    col->setCollisionShape(shape);
    col->setUserIndex(static_cast<int>(i) + user_index_offset);
    if (k < 0) {
      col->setCollisionFlags(col->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
      world.addCollisionObject(col.get(), filter.base_group, filter.base_mask);
      mb.setBaseCollider(col.get());
    } else {
      world.addCollisionObject(col.get(), filter.link_group, filter.link_mask);
      mb.getLink(k).m_collider = col.get();
    }
    out.collider[i] = col.get();
    out.colliders.push_back(std::move(col));
  }
}

// Self-collision OFF: adjacent primitives of this URDF overlap at the joints by design, and the real arm
// has no self-collision model either. Link damping 0: URDF joint damping is applied by World. Then
// finalizeMultiDof, the base at world_T_base, forwardKinematics, updateCollisionObjectWorldTransforms and
// addMultiBody.
void finalize_into_world(const Eigen::Isometry3d& world_T_base, const MassFrame& base, btMultiBody& mb,
                         btMultiBodyDynamicsWorld& world) {
  mb.setHasSelfCollision(false);
  mb.setLinearDamping(0);
  mb.setAngularDamping(0);
  mb.finalizeMultiDof();
  mb.setBaseWorldTransform(to_bt(Eigen::Isometry3d(world_T_base * base.link_T_com)));
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  mb.forwardKinematics(scratch_q, scratch_m);
  mb.updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
  world.addMultiBody(&mb);
}

// A btMultiBodyJointLimitConstraint per revolute/prismatic joint.
void add_joint_limits(const RobotModel& model, btMultiBodyDynamicsWorld& world, btMultiBody& mb,
                      BuiltMultiBody& out) {
  for (size_t i = 1; i < model.links.size(); ++i) {
    const LinkSpec& l = model.links[i];
    if (l.is_frame()) continue;
    if (l.joint.type != JointType::kRevolute && l.joint.type != JointType::kPrismatic) continue;
    auto lim =
        std::make_unique<btMultiBodyJointLimitConstraint>(&mb, out.bt_index[i], l.joint.lower, l.joint.upper);
    world.addMultiBodyConstraint(lim.get());
    out.limits.push_back(std::move(lim));
  }
}

}  // namespace

std::unique_ptr<btCollisionShape> make_shape(const Geometry& g) {
  std::unique_ptr<btCollisionShape> s;
  switch (g.type) {
    case GeometryType::kBox:
      s = std::make_unique<btBoxShape>(to_bt(Eigen::Vector3d(0.5 * g.size_m)));
      break;
    case GeometryType::kCylinder:
      s = std::make_unique<btCylinderShapeZ>(btVector3(g.size_m.x(), g.size_m.x(), 0.5 * g.size_m.z()));
      break;
    case GeometryType::kSphere:
      s = std::make_unique<btSphereShape>(g.size_m.x());
      break;
  }
  s->setMargin(kCollisionMargin);
  return s;
}

BuiltMultiBody build_multibody(const RobotModel& model, const Eigen::Isometry3d& world_T_base,
                               btMultiBodyDynamicsWorld& world, const CollisionFilter& filter,
                               int user_index_offset) {
  const size_t n = model.links.size();
  BuiltMultiBody out;
  out.bt_index.assign(n, -1);
  out.com_T_link.assign(n, Eigen::Isometry3d::Identity());
  out.collider.assign(n, nullptr);
  // bodies and frames, the multibody with its fixed base
  int num_bt_links = 0;
  const std::vector<MassFrame> mf = assign_bodies(model, out, num_bt_links);
  out.body = std::make_unique<btMultiBody>(num_bt_links, mf[0].mass, to_bt(mf[0].diag), /*fixedBase=*/true,
                                           /*canSleep=*/false);
  btMultiBody& mb = *out.body;
  // joints, colliders, the finished multibody in the world, joint limits
  setup_joints(model, mf, out, mb);
  add_colliders(model, world, filter, user_index_offset, mb, out);
  finalize_into_world(world_T_base, mf[0], mb, world);
  add_joint_limits(model, world, mb, out);
  return out;
}

void remove_multibody(BuiltMultiBody& built, btMultiBodyDynamicsWorld& world) {
  for (auto& l : built.limits) world.removeMultiBodyConstraint(l.get());
  if (built.body) world.removeMultiBody(built.body.get());
  for (auto& c : built.colliders) world.removeCollisionObject(c.get());
}

Eigen::Isometry3d com_pose(const btMultiBody& body, int k) {
  if (k < 0) return to_eigen(body.getBaseWorldTransform());
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = to_eigen(body.localFrameToWorld(k, btMatrix3x3::getIdentity()));
  t.translation() = to_eigen(body.localPosToWorld(k, btVector3(0, 0, 0)));
  return t;
}

}  // namespace vsgrasp::sim
