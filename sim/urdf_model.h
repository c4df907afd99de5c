// A validated, Bullet-free description of a URDF robot: links in depth-first order, their joints,
// inertials, primitive shapes and massless frames. Read with urdfdom plus our own structural checks.
// control/ may use this header for kinematics: it includes no Bullet or urdfdom headers.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>
#include "common/user_input_error.h"

namespace vsgrasp::sim {

/// A URDF that cannot be loaded. The message names the file (and the line where one is known), the
/// problem and the remedy, e.g. "URDF '/x/r.urdf' line 12: revolute joint 'j1' has no <limit> ...".
class UrdfError : public std::runtime_error, public UserInputError {
 public:
  using std::runtime_error::runtime_error;
};

enum class JointType { kFixed, kRevolute, kContinuous, kPrismatic };

enum class GeometryType { kBox, kCylinder, kSphere };

/// A primitive shape in its own frame. Box: full edge lengths (x, y, z). Cylinder: (radius, radius,
/// length), axis along the shape frame's z (URDF convention). Sphere: (radius, radius, radius). [m]
struct Geometry {
  GeometryType type = GeometryType::kBox;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
};

struct CollisionShape {
  Geometry geometry;
  Eigen::Isometry3d link_T_shape = Eigen::Isometry3d::Identity();
};

struct VisualShape {
  Geometry geometry;
  Eigen::Isometry3d link_T_shape = Eigen::Isometry3d::Identity();
  Eigen::Vector4f rgba = Eigen::Vector4f(0.5f, 0.5f, 0.5f, 1.0f);  // material colour, grey if none
};

/// Mass properties. link_T_com: the URDF <inertial> origin; inertia_kgm2 is about the COM, expressed
/// in the link_T_com frame (as in the URDF).
struct Inertial {
  double mass_kg = 0;
  Eigen::Isometry3d link_T_com = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();
};

/// The joint that connects a link to its parent. Values are the URDF's; Bullet ignores velocity,
/// effort, damping and friction, so sim::World applies them itself (docs/sim.md).
struct JointSpec {
  std::string name;
  JointType type = JointType::kFixed;
  Eigen::Isometry3d parent_T_joint = Eigen::Isometry3d::Identity();  // <origin>
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();                   // unit, joint frame
  double lower = 0, upper = 0;  // [rad] or [m]; only meaningful for kRevolute and kPrismatic
  double velocity = 0;          // max speed [rad/s] or [m/s]
  double effort = 0;            // max torque [N m] or force [N]
  double damping = 0;           // viscous [N m s/rad] or [N s/m]
  double friction = 0;          // Coulomb [N m] or [N]
};

/// One URDF link. A link without <inertial> is a *frame*: it must hang from its parent by a fixed
/// joint and have only frame children; the simulator gives it no body.
struct LinkSpec {
  std::string name;
  int parent = -1;  // index into RobotModel::links, -1 for the root
  JointSpec joint;  // joint from the parent (unused for the root)
  std::optional<Inertial> inertial;
  std::vector<CollisionShape> collisions;
  std::vector<VisualShape> visuals;
  bool is_frame() const { return !inertial.has_value(); }
};

/// A robot as a tree. links[0] is the root; links are in depth-first order (parent before child,
/// siblings in the order their joints appear in the file), so indices are stable for a given file.
struct RobotModel {
  std::string name;
  std::string source;  // file path (or the name given to parse_urdf_string)
  std::vector<LinkSpec> links;

  /// Index of the link with this name; throws std::invalid_argument listing the known names.
  int link_index(const std::string& link_name) const;
  /// Index of the link whose parent joint has this name; throws std::invalid_argument.
  int joint_link_index(const std::string& joint_name) const;
  /// Transform from the parent link frame to this link's frame at joint position q [rad or m]:
  /// parent_T_joint * motion(q) (rotation about / translation along the axis; q ignored if fixed).
  Eigen::Isometry3d parent_T_link(int link, double q) const;
};

/// Reads and validates a URDF file. Throws UrdfError for: a missing or unreadable file, malformed
/// XML, a revolute/prismatic joint without <limit> (or without velocity/effort), an unsupported joint
/// type (floating, planar), a structure that is not one tree (several roots, a link with two parents,
/// a cycle, a joint naming an unknown link), a <mesh> geometry, and a moving link without <inertial>.
RobotModel load_urdf(const std::string& path);

/// As load_urdf, from a string; source_name stands for the file in messages.
RobotModel parse_urdf_string(const std::string& xml, const std::string& source_name);

/// The default robot: VSGRASP_ASSETS_DIR/rvm2/rvm2.urdf.
std::string default_urdf_path();

}  // namespace vsgrasp::sim
