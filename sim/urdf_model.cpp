#include "sim/urdf_model.h"

#include "sim/urdf_strict.h"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "common/assets_dir.h"
#include "common/urdf_pose.h"

namespace vsgrasp::sim {
namespace {

[[noreturn]] void fail(const std::string& source, int line, const std::string& what) {
  std::ostringstream os;
  os << "URDF '" << source << "'";
  if (line > 0) os << " line " << line;
  os << ": " << what;
  throw UrdfError(os.str());
}

std::string attr(const TiXmlElement* e, const char* name) {
  const char* v = e->Attribute(name);
  return v ? std::string(v) : std::string();
}

// What the structural pre-pass learns: joints in file order (child link name per joint).
struct Structure {
  std::vector<std::string> joint_order;  // joint names, file order
};

// Geometry elements we support; anything else (mesh, capsule) is rejected with the line.
void check_geometry(const std::string& source, const TiXmlElement* owner, const std::string& link,
                    const char* kind) {
  for (const TiXmlElement* v = owner->FirstChildElement(kind); v; v = v->NextSiblingElement(kind)) {
    const TiXmlElement* g = v->FirstChildElement("geometry");
    if (!g) fail(source, v->Row(), "link '" + link + "' has a <" + kind + "> without <geometry>");
    const TiXmlElement* shape = g->FirstChildElement();
    if (!shape) fail(source, g->Row(), "link '" + link + "': empty <geometry>");
    const std::string s = shape->Value();
    if (s != "box" && s != "cylinder" && s != "sphere") {
      fail(source, shape->Row(),
           "link '" + link + "': unsupported geometry <" + s + "> in <" + kind +
               "> (only box, cylinder and sphere are supported: replace the mesh by primitives)");
    }
  }
}

// Every <link>: named, once, with supported geometry. Returns each link's line.
std::map<std::string, int> check_links(const TiXmlElement* robot, const std::string& source) {
  std::map<std::string, int> link_line;
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const std::string name = attr(l, "name");
    if (name.empty()) fail(source, l->Row(), "<link> without a name");
    if (!link_line.emplace(name, l->Row()).second) {
      fail(source, l->Row(),
           "link '" + name + "' is defined twice (first at line " + std::to_string(link_line[name]) + ")");
    }
    check_geometry(source, l, name, "visual");
    check_geometry(source, l, name, "collision");
  }
  if (link_line.empty()) fail(source, robot->Row(), "no <link> in <robot>");
  return link_line;
}

// One <joint>'s own checks: a supported type, a <limit> with velocity and effort where the type needs one.
void check_joint_type(const TiXmlElement* j, const std::string& name, const std::string& type,
                      const std::string& source) {
  const int line = j->Row();
  if (type != "revolute" && type != "continuous" && type != "prismatic" && type != "fixed") {
    fail(source, line,
         "joint '" + name + "' has type '" + type +
             "': only revolute, continuous, prismatic and fixed joints are supported");
  }
  if (type == "revolute" || type == "prismatic") {
    const TiXmlElement* lim = j->FirstChildElement("limit");
    if (!lim) {
      fail(
          source, line,
          type + " joint '" + name + "' has no <limit>: add <limit lower=.. upper=.. effort=.. velocity=..>");
    }
    if (!lim->Attribute("velocity") || !lim->Attribute("effort")) {
      fail(source, lim->Row(),
           "joint '" + name + "': <limit> needs velocity and effort (the simulator enforces both)");
    }
  }
}

// The links' tree as the joints make it: child link -> its parent joint, parent link -> child links.
struct JointTree {
  std::map<std::string, std::string> parent_joint;
  std::map<std::string, std::vector<std::string>> children;
};

// Every <joint>: its own checks, known parent and child links, one parent joint per link. Returns the
// tree and, in st, the joints' file order.
JointTree check_joints(const TiXmlElement* robot, const std::map<std::string, int>& link_line,
                       const std::string& source, Structure& st) {
  JointTree tree;
  std::map<std::string, int> joint_line;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string name = attr(j, "name");
    const std::string type = attr(j, "type");
    const int line = j->Row();
    if (name.empty()) fail(source, line, "<joint> without a name");
    if (!joint_line.emplace(name, line).second) fail(source, line, "joint '" + name + "' is defined twice");
    check_joint_type(j, name, type, source);
    const TiXmlElement* p = j->FirstChildElement("parent");
    const TiXmlElement* c = j->FirstChildElement("child");
    const std::string pl = p ? attr(p, "link") : std::string();
    const std::string cl = c ? attr(c, "link") : std::string();
    if (pl.empty() || cl.empty()) {
      fail(source, line, "joint '" + name + "' needs <parent link=..> and <child link=..>");
    }
    if (!link_line.count(pl))
      fail(source, line, "joint '" + name + "' names unknown parent link '" + pl + "'");
    if (!link_line.count(cl))
      fail(source, line, "joint '" + name + "' names unknown child link '" + cl + "'");
    auto [it, fresh] = tree.parent_joint.emplace(cl, name);
    if (!fresh) {
      fail(source, line,
           "not a tree: link '" + cl + "' has two parent joints, '" + it->second + "' (line " +
               std::to_string(joint_line[it->second]) + ") and '" + name + "'");
    }
    tree.children[pl].push_back(cl);
    st.joint_order.push_back(name);
  }
  return tree;
}

// One root, and every link reachable from it (a cycle elsewhere leaves some unreachable).
void check_tree(const std::map<std::string, int>& link_line, JointTree& tree, const std::string& source) {
  std::vector<std::string> roots;
  for (const auto& [name, line] : link_line) {
    if (!tree.parent_joint.count(name)) roots.push_back(name);
  }
  if (roots.empty()) {
    fail(source, 0, "not a tree: every link has a parent joint, so the joints form a cycle");
  }
  if (roots.size() > 1) {
    std::string names;
    for (const auto& r : roots) names += (names.empty() ? "'" : ", '") + r + "'";
    fail(source, 0, "not a tree: several root links (" + names + "); connect them with joints");
  }
  std::set<std::string> seen;
  std::vector<std::string> stack{roots.front()};
  while (!stack.empty()) {
    const std::string l = stack.back();
    stack.pop_back();
    if (!seen.insert(l).second) continue;
    for (const auto& c : tree.children[l]) stack.push_back(c);
  }
  if (seen.size() != link_line.size()) {
    std::string names;
    for (const auto& [name, line] : link_line) {
      if (!seen.count(name)) names += (names.empty() ? "'" : ", '") + name + "'";
    }
    fail(source, 0,
         "not a tree: links " + names + " are not reachable from root '" + roots.front() +
             "' (the joints between them form a cycle)");
  }
}

// The offset of the first byte that does not continue a well-formed UTF-8 sequence, or npos. TinyXML
// 2.6 (urdfdom's parser) steps over a multi-byte character by the length its lead byte announces, past
// the end of the text when the text ends inside one: a heap read overflow (found by tests/fuzz/urdf).
std::size_t first_invalid_utf8(const std::string& text) {
  const auto* b = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = b[i];
    const std::size_t len = c < 0x80           ? 1
                            : (c >> 5) == 0x6  ? 2
                            : (c >> 4) == 0xE  ? 3
                            : (c >> 3) == 0x1E ? 4
                                               : 0;
    if (len == 0 || i + len > n) return i;
    for (std::size_t k = 1; k < len; ++k)
      if ((b[i + k] & 0xC0) != 0x80) return i;
    i += len;
  }
  return std::string::npos;
}

// Checks what urdfdom reports only through console_bridge (or not at all): XML syntax, joint limits,
// tree structure, unsupported geometry. Returns the joint order of the file.
Structure check_structure(const std::string& xml, const std::string& source) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    fail(source, doc.ErrorRow(), std::string("malformed XML: ") + doc.ErrorDesc() + " (fix the XML syntax)");
  }
  const TiXmlElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Value()) != "robot") {
    fail(source, robot ? robot->Row() : 0, "the root element must be <robot>");
  }
  const std::map<std::string, int> link_line = check_links(robot, source);
  Structure st;
  JointTree tree = check_joints(robot, link_line, source, st);
  check_tree(link_line, tree, source);
  return st;
}

Geometry to_geometry(const urdf::Geometry& g) {
  Geometry out;
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      out.type = GeometryType::kBox;
      out.size_m = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      out.type = GeometryType::kCylinder;
      out.size_m = Eigen::Vector3d(c.radius, c.radius, c.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(g);
      out.type = GeometryType::kSphere;
      out.size_m = Eigen::Vector3d::Constant(s.radius);
      break;
    }
    default:
      break;  // rejected in check_structure
  }
  return out;
}

// urdfdom's model; it logs (and drops) what it cannot parse: each such message is an error here.
urdf::ModelInterfaceSharedPtr parse_with_urdfdom(const std::string& xml, const std::string& source) {
  urdf::ModelInterfaceSharedPtr model;
  {
    UrdfdomErrorCapture capture;
    model = urdf::parseURDF(xml);
    if (!capture.errors().empty()) {
      std::string all;
      for (const auto& e : capture.errors()) all += (all.empty() ? "" : "; ") + e;
      fail(source, 0, "urdfdom could not parse part of it (it would drop that element and go on): " + all);
    }
  }
  if (!model) {
    fail(source, 0, "urdfdom rejected the file");
  }
  return model;
}

JointType joint_type(const urdf::Joint& uj) {
  switch (uj.type) {
    case urdf::Joint::REVOLUTE:
      return JointType::kRevolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::kContinuous;
    case urdf::Joint::PRISMATIC:
      return JointType::kPrismatic;
    default:
      return JointType::kFixed;
  }
}

// A link's parent joint: type, origin, unit axis (moving joints), limits and dynamics as the URDF gives
// them; throws for a zero axis or lower > upper.
JointSpec joint_spec(const urdf::Joint& uj, const std::string& source) {
  JointSpec js;
  js.name = uj.name;
  js.type = joint_type(uj);
  js.parent_T_joint = urdf_pose_to_isometry(uj.parent_to_joint_origin_transform);
  const Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
  if (js.type != JointType::kFixed) {
    if (axis.norm() < 1e-9) fail(source, 0, "joint '" + js.name + "' has a zero <axis>");
    js.axis = axis.normalized();
  }
  if (uj.limits) {
    js.lower = uj.limits->lower;
    js.upper = uj.limits->upper;
    js.velocity = uj.limits->velocity;
    js.effort = uj.limits->effort;
    if ((js.type == JointType::kRevolute || js.type == JointType::kPrismatic) && !(js.lower <= js.upper)) {
      fail(source, 0, "joint '" + js.name + "': <limit> lower > upper");
    }
  }
  if (uj.dynamics) {
    js.damping = uj.dynamics->damping;
    js.friction = uj.dynamics->friction;
  }
  return js;
}

// A link's <inertial>: mass (> 0, or it throws), COM frame and inertia.
Inertial inertial(const urdf::Inertial& ui, const std::string& link, const std::string& source) {
  Inertial in;
  in.mass_kg = ui.mass;
  in.link_T_com = urdf_pose_to_isometry(ui.origin);
  in.inertia_kgm2 << ui.ixx, ui.ixy, ui.ixz, ui.ixy, ui.iyy, ui.iyz, ui.ixz, ui.iyz, ui.izz;
  if (!(in.mass_kg > 0)) fail(source, 0, "link '" + link + "': <mass> must be > 0");
  return in;
}

// The depth-first walk's next link: its name, its parent's index in RobotModel::links, its parent joint.
struct TreeItem {
  std::string link;
  int parent;
  urdf::JointConstSharedPtr joint;
};

// One link: its parent joint, inertial, collision and visual shapes (grey where no material).
LinkSpec link_spec(const urdf::Link& ul, const TreeItem& it, const std::string& source) {
  LinkSpec ls;
  ls.name = ul.name;
  ls.parent = it.parent;
  if (it.joint) ls.joint = joint_spec(*it.joint, source);
  if (ul.inertial) ls.inertial = inertial(*ul.inertial, ls.name, source);
  for (const auto& c : ul.collision_array) {
    ls.collisions.push_back({to_geometry(*c->geometry), urdf_pose_to_isometry(c->origin)});
  }
  for (const auto& v : ul.visual_array) {
    VisualShape vs{to_geometry(*v->geometry), urdf_pose_to_isometry(v->origin), {0.5f, 0.5f, 0.5f, 1.0f}};
    if (v->material) {
      const auto& col = v->material->color;
      vs.rgba = Eigen::Vector4f(col.r, col.g, col.b, col.a);
    }
    ls.visuals.push_back(vs);
  }
  return ls;
}

// Frames (links without <inertial>) hang by a fixed joint from a frame or a body and have only frame
// children: a body may not hang from a frame (except a massless root, which is the fixed base).
void check_frame_rules(const LinkSpec& ls, const TreeItem& it, const RobotModel& out,
                       const std::string& source) {
  if (ls.is_frame() && it.joint && it.joint->type != urdf::Joint::FIXED) {
    fail(source, 0,
         "link '" + ls.name + "' has no <inertial> but moves with joint '" + it.joint->name +
             "': give it an <inertial> (links without one are treated as fixed frames)");
  }
  if (!ls.is_frame() && it.parent > 0 && out.links[static_cast<size_t>(it.parent)].is_frame()) {
    fail(source, 0,
         "link '" + ls.name + "' has an <inertial> but hangs from frame '" +
             out.links[static_cast<size_t>(it.parent)].name +
             "' (a link without <inertial>): give that link an <inertial>");
  }
}

}  // namespace

int RobotModel::link_index(const std::string& link_name) const {
  for (size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  std::string names;
  for (const auto& l : links) names += (names.empty() ? "" : ", ") + l.name;
  throw std::invalid_argument("robot '" + name + "': no link '" + link_name + "' (links: " + names + ")");
}

int RobotModel::joint_link_index(const std::string& joint_name) const {
  for (size_t i = 1; i < links.size(); ++i) {
    if (links[i].joint.name == joint_name) return static_cast<int>(i);
  }
  std::string names;
  for (size_t i = 1; i < links.size(); ++i) names += (names.empty() ? "" : ", ") + links[i].joint.name;
  throw std::invalid_argument("robot '" + name + "': no joint '" + joint_name + "' (joints: " + names + ")");
}

Eigen::Isometry3d RobotModel::parent_T_link(int link, double q) const {
  const JointSpec& j = links.at(static_cast<size_t>(link)).joint;
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  switch (j.type) {
    case JointType::kRevolute:
    case JointType::kContinuous:
      m.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
      break;
    case JointType::kPrismatic:
      m.translation() = q * j.axis;
      break;
    case JointType::kFixed:
      break;
  }
  return j.parent_T_joint * m;
}

RobotModel parse_urdf_string(const std::string& xml, const std::string& source) {
  if (const std::size_t bad = first_invalid_utf8(xml); bad != std::string::npos)
    fail(
        source, static_cast<int>(std::count(xml.begin(), xml.begin() + static_cast<long>(bad), '\n')) + 1,
        "byte " + std::to_string(bad) + " is not valid UTF-8 (a URDF is UTF-8 text: save the file as UTF-8)");
  const Structure st = check_structure(xml, source);
  const urdf::ModelInterfaceSharedPtr model = parse_with_urdfdom(xml, source);
  RobotModel out;
  out.name = model->getName();
  out.source = source;
  // children of each link, in the file order of their joints (urdfdom's order is alphabetical)
  std::map<std::string, std::vector<urdf::JointConstSharedPtr>> child_joints;
  for (const auto& jn : st.joint_order) {
    const urdf::JointConstSharedPtr j = model->getJoint(jn);
    child_joints[j->parent_link_name].push_back(j);
  }
  // depth-first from the root; the stack holds (link name, parent index, parent joint)
  std::vector<TreeItem> stack{{model->getRoot()->name, -1, nullptr}};
  while (!stack.empty()) {
    TreeItem it = std::move(stack.back());
    stack.pop_back();
    LinkSpec ls = link_spec(*model->getLink(it.link), it, source);
    check_frame_rules(ls, it, out, source);
    const int index = static_cast<int>(out.links.size());
    out.links.push_back(std::move(ls));
    // push children in reverse so the first joint in the file is visited first
    const auto& cj = child_joints[it.link];
    for (auto j = cj.rbegin(); j != cj.rend(); ++j) stack.push_back({(*j)->child_link_name, index, *j});
  }
  check_model_values(out, source);
  return out;
}

RobotModel load_urdf(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, 0, "cannot open the file (does it exist and is it readable?)");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_urdf_string(ss.str(), path);
}

std::string default_urdf_path() { return assets_dir() + "/rvm2/rvm2.urdf"; }

}  // namespace vsgrasp::sim
