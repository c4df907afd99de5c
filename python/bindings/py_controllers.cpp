#include "python/bindings/py_controllers.h"

#include <memory>

#include "python/bindings/convert.h"
#include "runs/api/user_controllers.h"

namespace vsgrasp::python {
namespace {

// the KeyboardInterrupt (or SystemExit) a callback saw, kept until the run has unwound
py::error_already_set* pending_interrupt = nullptr;

void keep_interrupt(py::error_already_set e) {
  delete pending_interrupt;
  pending_interrupt = new py::error_already_set(std::move(e));
}

py::object registered(const std::string& name) {
  return py::module_::import("vsgrasp._vsgrasp").attr("_controllers")[py::str(name)];
}

// calls `method` of the user's object; Python exceptions become the episode's controller_error, Ctrl-C
// stops the run
py::object call(const py::object& obj, const char* method, const std::string& what, const py::object& arg) {
  try {
    return obj.attr(method)(arg);
  } catch (py::error_already_set& e) {
    if (e.matches(PyExc_KeyboardInterrupt) || e.matches(PyExc_SystemExit)) {
      keep_interrupt(std::move(e));
      throw runs::RunInterrupted("interrupted in " + what);
    }
    throw runs::ControllerError(describe_python_error(e, what));
  }
}

// the controller object of one episode: a fresh instance of a class, else the registered instance; its
// reset(info) runs when it has one
py::object episode_object(const std::string& name, const runs::ControllerContext& c) {
  py::object obj = registered(name);
  if (py::isinstance<py::type>(obj)) {
    try {
      obj = obj();
    } catch (py::error_already_set& e) {
      throw runs::ControllerError(describe_python_error(e, name + "()"));
    }
  }
  if (py::hasattr(obj, "reset")) call(obj, "reset", name + ".reset()", episode_info(c));
  return obj;
}

class PythonServoLaw : public control::ServoLaw {
 public:
  PythonServoLaw(std::string name, py::object law) : name_(std::move(name)), law_(std::move(law)) {}
  ~PythonServoLaw() override {
    py::gil_scoped_acquire gil;
    law_ = py::object();
  }
  control::ServoCommand command(const control::IbvsOutput& ibvs, double t_s) override {
    const py::object r = call(law_, "command", name_ + ".command()", servo_frame(ibvs, t_s));
    control::ServoCommand c;
    if (r.is_none()) {
      c.kind = control::ServoCommand::Kind::kFallback;
      return c;
    }
    c.qdot_radps = checked_vector(r, 5, name_ + ".command()");
    return c;
  }
  void pause(double t_s) override {
    if (PyErr_CheckSignals() != 0) {  // Ctrl-C while the stage does not servo
      keep_interrupt(py::error_already_set());
      throw runs::RunInterrupted("interrupted");
    }
    if (py::hasattr(law_, "pause")) call(law_, "pause", name_ + ".pause()", py::float_(t_s));
  }

 private:
  std::string name_;
  py::object law_;
};

// a full controller's update(obs) -> [5 joint speeds, gripper]: the gripper closes at >= 0.5
runs::ActionController::Source action_source(const std::string& name, py::object obj) {
  auto holder = std::shared_ptr<py::object>(new py::object(std::move(obj)), [](py::object* p) {
    py::gil_scoped_acquire gil;
    delete p;
  });
  return [name, holder](const control::ControllerInput& input) {
    const py::object r = call(*holder, "update", name + ".update()", controller_observation(input));
    const Eigen::VectorXd v = checked_vector(r, 6, name + ".update()");
    runs::Action a;
    a.qdot_radps = v.head<5>();
    if (!(v(5) >= 0.0 && v(5) <= 1.0))
      throw runs::ControllerError(name + ".update() returned gripper = " + std::to_string(v(5)) +
                                  " (element 5); allowed: [0, 1], >= 0.5 closes");
    a.close_gripper = v(5) >= 0.5;
    return a;
  };
}

}  // namespace

bool restore_pending_interrupt() {
  if (!pending_interrupt) return false;
  pending_interrupt->restore();
  delete pending_interrupt;
  pending_interrupt = nullptr;
  return true;
}

void register_python_controller(const std::string& name, const std::string& version, const std::string& kind,
                                const std::string& description, py::object controller) {
  py::module_::import("vsgrasp._vsgrasp").attr("_controllers")[py::str(name)] = std::move(controller);
  const runs::ControllerInfo info{name, version, description.empty() ? "a Python " + kind : description};
  if (kind == "servo_law") {
    runs::register_servo_law(info, [name](const runs::ControllerContext& c) {
      return std::make_unique<PythonServoLaw>(name, episode_object(name, c));
    });
  } else if (kind == "controller") {
    runs::register_action_controller(info, [name](const runs::ControllerContext& c) {
      return action_source(name, episode_object(name, c));
    });
  } else {
    throw std::invalid_argument("kind must be 'servo_law' or 'controller', not '" + kind + "'");
  }
}

}  // namespace vsgrasp::python
