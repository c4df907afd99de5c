// A Python object as a vsgrasp controller: a servo law (command(servo) -> 5 joint speeds, or None to give
// up the frame) inside the shipped grasp stage, or a full controller (update(obs) -> 5 joint speeds and
// the gripper command). The objects live in the module's `_controllers` dict under their names, so no
// Python object outlives the interpreter in C++'s static registry.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace vsgrasp::python {

namespace py = pybind11;

/// Registers (or re-registers) `controller` as --controller `name`: kind "servo_law" or "controller".
/// `controller` is an instance (reused: its reset(info) runs at each episode) or a class (one instance
/// per episode).
void register_python_controller(const std::string& name, const std::string& version, const std::string& kind,
                                const std::string& description, py::object controller);

/// When a callback saw KeyboardInterrupt (or SystemExit) and stopped the run: puts it back as Python's
/// current exception (the binding then raises it) and returns true.
bool restore_pending_interrupt();

}  // namespace vsgrasp::python
