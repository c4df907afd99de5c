// RobotModel -> btMultiBody with fixed base (docs/design.md §5). Internal to sim/: includes Bullet.
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "sim/urdf_model.h"

namespace vsgrasp::sim {

inline btVector3 to_bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d to_eigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
inline btMatrix3x3 to_bt(const Eigen::Matrix3d& m) {
  return btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
}
inline Eigen::Matrix3d to_eigen(const btMatrix3x3& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}
inline btTransform to_bt(const Eigen::Isometry3d& t) {
  return btTransform(to_bt(Eigen::Matrix3d(t.linear())), to_bt(Eigen::Vector3d(t.translation())));
}
inline Eigen::Isometry3d to_eigen(const btTransform& t) {
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.linear() = to_eigen(t.getBasis());
  r.translation() = to_eigen(t.getOrigin());
  return r;
}

/// Collision margin of every primitive [m] (Bullet's default 0.04 m would round the 10 mm finger pads).
inline constexpr double kCollisionMargin = 0.001;

/// A primitive collision shape for a URDF geometry (box, cylinder along z, sphere), margin set.
std::unique_ptr<btCollisionShape> make_shape(const Geometry& g);

/// What build_multibody creates; the caller owns it and must remove it from the world before
/// destroying it (remove_multibody).
struct BuiltMultiBody {
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  /// Per RobotModel link: the Bullet index carrying it (-1 base, >= 0 a multibody link); frames get
  /// the index of the body they hang from.
  std::vector<int> bt_index;
  /// Per RobotModel link: com_T_link, the link frame in that Bullet body's centre-of-mass frame.
  std::vector<Eigen::Isometry3d> com_T_link;
  /// Per RobotModel link: its collider (nullptr for frames and links without <collision>).
  std::vector<btMultiBodyLinkCollider*> collider;
};

struct CollisionFilter {
  int base_group, base_mask, link_group, link_mask;
};

/// Builds the multibody in this order (docs/design.md §5): links in RobotModel (depth-first) order,
/// COM-frame transforms A = T_pi^-1 T_pj and B = T_ci^-1, colliders, self-collision OFF, link damping 0,
/// finalizeMultiDof, base at world_T_base, forwardKinematics, updateCollisionObjectWorldTransforms,
/// addMultiBody; then a btMultiBodyJointLimitConstraint per revolute/prismatic joint. All joints at 0.
/// Collider user index = link index + user_index_offset.
BuiltMultiBody build_multibody(const RobotModel& model, const Eigen::Isometry3d& world_T_base,
                               btMultiBodyDynamicsWorld& world, const CollisionFilter& filter,
                               int user_index_offset);

/// Removes what build_multibody added to the world.
void remove_multibody(BuiltMultiBody& built, btMultiBodyDynamicsWorld& world);

/// World pose of the centre-of-mass frame of Bullet link index k (-1 = base), from the multibody's
/// cached joint state (localFrameToWorld / localPosToWorld).
Eigen::Isometry3d com_pose(const btMultiBody& body, int k);

}  // namespace vsgrasp::sim
