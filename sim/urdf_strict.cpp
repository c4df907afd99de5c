#include "sim/urdf_strict.h"

#include <console_bridge/console.h>

#include <cmath>
#include <numbers>
#include <sstream>

namespace vsgrasp::sim {

struct UrdfdomErrorCapture::Handler : console_bridge::OutputHandler {
  std::vector<std::string> errors;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
  }
};

UrdfdomErrorCapture::UrdfdomErrorCapture() : handler_(std::make_unique<Handler>()) {
  console_bridge::useOutputHandler(handler_.get());
}

UrdfdomErrorCapture::~UrdfdomErrorCapture() { console_bridge::restorePreviousOutputHandler(); }

const std::vector<std::string>& UrdfdomErrorCapture::errors() const { return handler_->errors; }

namespace {

constexpr double kMaxLengthM = 10.0;  // any offset or shape size
constexpr double kMaxMassKg = 1e4;
constexpr double kMaxInertia = 1e4;  // kg m^2
constexpr double kMaxPrismaticM = 10.0;
constexpr double kMaxSpeed = 1e3;   // rad/s or m/s
constexpr double kMaxEffort = 1e6;  // N m or N
constexpr double kMaxDampingFriction = 1e6;

class Checker {
 public:
  explicit Checker(std::string source) : source_(std::move(source)) {}

  void in(const std::string& what, const std::string& name) { where_ = what + " '" + name + "'"; }

  void value(const std::string& what, double v, double lo, double hi, bool lo_open = false) {
    const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
    if (ok) return;
    std::ostringstream os;
    os << "URDF '" << source_ << "': " << where_ << ": " << what << " = " << v
       << " (allowed: " << (lo_open ? "(" : "[") << lo << ", " << hi << "], finite)";
    throw UrdfError(os.str());
  }

  void pose(const std::string& what, const Eigen::Isometry3d& t) {
    for (int i = 0; i < 3; ++i) value(what + " xyz", t.translation()(i), -kMaxLengthM, kMaxLengthM);
    if (!t.linear().allFinite())
      throw UrdfError("URDF '" + source_ + "': " + where_ + ": " + what + " rpy is not finite");
  }

  void geometry(const std::string& what, const Geometry& g) {
    for (int i = 0; i < 3; ++i) value(what + " size", g.size_m(i), 0.0, kMaxLengthM, true);
  }

 private:
  std::string source_;
  std::string where_;
};

}  // namespace

void check_model_values(const RobotModel& model, const std::string& source) {
  Checker c(source);
  constexpr double kTwoPi = 2 * std::numbers::pi;
  for (const LinkSpec& l : model.links) {
    c.in("link", l.name);
    for (const auto& s : l.collisions) {
      c.pose("<collision> origin", s.link_T_shape);
      c.geometry("<collision> geometry", s.geometry);
    }
    for (const auto& s : l.visuals) {
      c.pose("<visual> origin", s.link_T_shape);
      c.geometry("<visual> geometry", s.geometry);
    }
    if (l.inertial) {
      c.value("<mass>", l.inertial->mass_kg, 0.0, kMaxMassKg, true);
      c.pose("<inertial> origin", l.inertial->link_T_com);
      const Eigen::Matrix3d& i = l.inertial->inertia_kgm2;
      for (int r = 0; r < 3; ++r) {
        c.value("<inertia> diagonal", i(r, r), 0.0, kMaxInertia);
        for (int k = 0; k < 3; ++k) c.value("<inertia>", i(r, k), -kMaxInertia, kMaxInertia);
      }
    }
    if (l.parent < 0) continue;
    const JointSpec& j = l.joint;
    c.in("joint", j.name);
    c.pose("<origin>", j.parent_T_joint);
    for (int k = 0; k < 3; ++k) c.value("<axis>", j.axis(k), -1.0, 1.0);
    if (j.type == JointType::kRevolute) {
      c.value("<limit> lower", j.lower, -kTwoPi, kTwoPi);
      c.value("<limit> upper", j.upper, -kTwoPi, kTwoPi);
    } else if (j.type == JointType::kPrismatic) {
      c.value("<limit> lower", j.lower, -kMaxPrismaticM, kMaxPrismaticM);
      c.value("<limit> upper", j.upper, -kMaxPrismaticM, kMaxPrismaticM);
    }
    if (j.type == JointType::kRevolute || j.type == JointType::kPrismatic) {
      c.value("<limit> velocity", j.velocity, 0.0, kMaxSpeed, true);
      c.value("<limit> effort", j.effort, 0.0, kMaxEffort, true);
    }
    c.value("<dynamics> damping", j.damping, 0.0, kMaxDampingFriction);
    c.value("<dynamics> friction", j.friction, 0.0, kMaxDampingFriction);
  }
}

}  // namespace vsgrasp::sim
