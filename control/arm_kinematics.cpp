#include "control/arm_kinematics.h"

#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/assets_dir.h"
#include "common/urdf_pose.h"

namespace vsgrasp::control {
namespace {

// ancestor_T_descendant along fixed joints only; throws if the path has a movable joint or does not exist.
Eigen::Isometry3d fixed_path(const urdf::ModelInterface& model, const std::string& ancestor,
                             const std::string& descendant, const std::string& source,
                             const std::string& what) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  std::string name = descendant;
  for (int guard = 0; name != ancestor; ++guard) {
    const urdf::LinkConstSharedPtr link = model.getLink(name);
    if (!link) throw KinematicsError(source + ": link '" + name + "' (" + what + ") not found");
    const urdf::JointConstSharedPtr joint = link->parent_joint;
    if (!joint || guard > 1000)
      throw KinematicsError(source + ": " + what + " '" + descendant + "' is not below link '" + ancestor +
                            "'");
    if (joint->type != urdf::Joint::FIXED)
      throw KinematicsError(source + ": " + what + " '" + descendant + "' must be rigidly fixed to '" +
                            ancestor + "', but joint '" + joint->name + "' between them is movable");
    t = urdf_pose_to_isometry(joint->parent_to_joint_origin_transform) * t;
    name = joint->parent_link_name;
  }
  return t;
}

Eigen::Isometry3d rotation_about(const Eigen::Vector3d& axis, double angle) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  return t;
}

Eigen::Matrix<double, 6, 6> block_rotation(const Eigen::Matrix3d& r) {
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  m.topLeftCorner<3, 3>() = r;
  m.bottomRightCorner<3, 3>() = r;
  return m;
}

}  // namespace

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

Matrix6d twist_transform(const Eigen::Isometry3d& b_T_a) {
  Matrix6d m = Matrix6d::Zero();
  const Eigen::Matrix3d r = b_T_a.linear();
  m.topLeftCorner<3, 3>() = r;
  m.topRightCorner<3, 3>() = skew(b_T_a.translation()) * r;
  m.bottomRightCorner<3, 3>() = r;
  return m;
}

std::string ArmKinematics::default_urdf_path() { return vsgrasp::assets_dir() + "/rvm2/rvm2.urdf"; }

ArmKinematics ArmKinematics::rvm2() { return from_urdf_file(default_urdf_path()); }

ArmKinematics ArmKinematics::from_urdf_file(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw KinematicsError("URDF file '" + path + "' cannot be read; check the path (default " +
                          default_urdf_path() + ")");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return from_urdf_string(buffer.str(), path);
}

ArmKinematics ArmKinematics::from_urdf_string(const std::string& xml, const std::string& source) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw KinematicsError("URDF '" + source + "' could not be parsed (urdfdom rejected it)");
  ArmKinematics k;
  k.source_ = source;
  std::string parent = kBaseLink;
  if (!model->getLink(kBaseLink))
    throw KinematicsError(source + ": base link '" + std::string(kBaseLink) + "' not found");
  for (int i = 0; i < kNumArmJoints; ++i) {
    const std::string name = kJointNames[i];
    const urdf::JointConstSharedPtr j = model->getJoint(name);
    if (!j) throw KinematicsError(source + ": arm joint '" + name + "' not found");
    if (j->type != urdf::Joint::REVOLUTE)
      throw KinematicsError(source + ": arm joint '" + name + "' must be of type revolute");
    if (!j->limits || !(j->limits->velocity > 0.0) || !(j->limits->upper > j->limits->lower))
      throw KinematicsError(source + ": arm joint '" + name +
                            "' needs <limit lower < upper and velocity > 0> (Table 1 ranges and speeds)");
    const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    if (!(axis.norm() > 0.5)) throw KinematicsError(source + ": arm joint '" + name + "' has a zero axis");
    // fixed joints between the previous link and this joint's parent fold into its origin
    const Eigen::Isometry3d pre =
        fixed_path(*model, parent, j->parent_link_name, source, "parent link of " + name);
    ArmJoint& a = k.joints_[i];
    a.name = name;
    a.parent_T_joint = pre * urdf_pose_to_isometry(j->parent_to_joint_origin_transform);
    a.axis = axis.normalized();
    a.lower_rad = j->limits->lower;
    a.upper_rad = j->limits->upper;
    a.max_speed_radps = j->limits->velocity;
    parent = j->child_link_name;
  }
  if (parent != kHandLink)
    throw KinematicsError(source + ": joint '" + std::string(kJointNames[4]) + "' must carry link '" +
                          kHandLink + "', it carries '" + parent + "'");
  k.hand_T_tcp_ = fixed_path(*model, kHandLink, kTcpFrame, source, "TCP frame");
  k.hand_T_camera_ = fixed_path(*model, kHandLink, kCameraFrame, source, "camera frame");
  return k;
}

Vector5d ArmKinematics::lower_rad() const {
  Vector5d v;
  for (int i = 0; i < kNumArmJoints; ++i) v(i) = joints_[i].lower_rad;
  return v;
}

Vector5d ArmKinematics::upper_rad() const {
  Vector5d v;
  for (int i = 0; i < kNumArmJoints; ++i) v(i) = joints_[i].upper_rad;
  return v;
}

Vector5d ArmKinematics::max_speed_radps() const {
  Vector5d v;
  for (int i = 0; i < kNumArmJoints; ++i) v(i) = joints_[i].max_speed_radps;
  return v;
}

bool ArmKinematics::within_limits(const Vector5d& q, double tol) const {
  for (int i = 0; i < kNumArmJoints; ++i)
    if (!(q(i) >= joints_[i].lower_rad - tol && q(i) <= joints_[i].upper_rad + tol)) return false;
  return true;
}

void ArmKinematics::chain(const Vector5d& q, std::array<Eigen::Vector3d, kNumArmJoints>* origins,
                          std::array<Eigen::Vector3d, kNumArmJoints>* axes,
                          Eigen::Isometry3d* base_T_hand) const {
  // fixed joints before J1 are folded into joints_[0].parent_T_joint
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < kNumArmJoints; ++i) {
    t = t * joints_[i].parent_T_joint;
    if (origins) (*origins)[i] = t.translation();
    if (axes) (*axes)[i] = t.linear() * joints_[i].axis;
    t = t * rotation_about(joints_[i].axis, q(i));
  }
  *base_T_hand = t;
}

Eigen::Isometry3d ArmKinematics::base_T_hand(const Vector5d& q) const {
  Eigen::Isometry3d t;
  chain(q, nullptr, nullptr, &t);
  return t;
}

Eigen::Isometry3d ArmKinematics::base_T_tcp(const Vector5d& q) const { return base_T_hand(q) * hand_T_tcp_; }

Eigen::Isometry3d ArmKinematics::base_T_camera(const Vector5d& q) const {
  return base_T_hand(q) * hand_T_camera_;
}

Jacobian6x5 ArmKinematics::jacobian_of(const Vector5d& q, const Eigen::Isometry3d& hand_T_frame) const {
  std::array<Eigen::Vector3d, kNumArmJoints> p, z;
  Eigen::Isometry3d base_T_hand;
  chain(q, &p, &z, &base_T_hand);
  const Eigen::Vector3d p_frame = (base_T_hand * hand_T_frame).translation();
  Jacobian6x5 j;
  // revolute joint i: v = z_i x (p - p_i), omega = z_i
  for (int i = 0; i < kNumArmJoints; ++i) {
    j.block<3, 1>(0, i) = z[i].cross(p_frame - p[i]);
    j.block<3, 1>(3, i) = z[i];
  }
  return j;
}

Jacobian6x5 ArmKinematics::jacobian_tcp(const Vector5d& q) const { return jacobian_of(q, hand_T_tcp_); }

Jacobian6x5 ArmKinematics::jacobian_camera(const Vector5d& q) const { return jacobian_of(q, hand_T_camera_); }

Jacobian6x5 ArmKinematics::ee_jacobian_in_ee(const Vector5d& q) const {
  return block_rotation(base_T_tcp(q).linear().transpose()) * jacobian_tcp(q);
}

Jacobian6x5 ArmKinematics::camera_jacobian_in_camera(const Vector5d& q) const {
  return block_rotation(base_T_camera(q).linear().transpose()) * jacobian_camera(q);
}

Matrix6d ArmKinematics::cVe() const { return twist_transform(tcp_T_camera().inverse()); }

}  // namespace vsgrasp::control
