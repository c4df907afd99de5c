// The C++ stepping environment (runs/api/env.h) for the Python Env (vsgrasp/env.py): the camera image as a
// numpy view of the frame buffer (no copy per frame), corners, joints and the labelled ground truth.
#pragma once

#include <pybind11/pybind11.h>

namespace vsgrasp::python {

void bind_env(pybind11::module_& m);

}  // namespace vsgrasp::python
