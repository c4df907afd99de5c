// _vsgrasp: the extension module under the vsgrasp Python package (python/vsgrasp/__init__.py).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "common/assets_dir.h"
#include "common/build_info.h"
#include "python/bindings/py_controllers.h"
#include "python/bindings/py_env.h"
#include "python/bindings/py_run.h"
#include "runs/controllers/controller_registry.h"

namespace py = pybind11;

PYBIND11_MODULE(_vsgrasp, m) {
  m.doc() = "vsgrasp's C++ core (use the vsgrasp package)";
  m.attr("__version__") = vsgrasp::tool_version();
  m.attr("build_commit") = vsgrasp::build_commit();
  m.attr("_controllers") = py::dict();  // the registered Python controllers, by name
  m.def("version_line", &vsgrasp::version_line);
  m.def("assets_dir", [] { return vsgrasp::assets_dir(); });  // the folder the C++ code reads its data from
  m.def("controller_names", &vsgrasp::runs::controller_names);
  m.def("register_controller", &vsgrasp::python::register_python_controller, py::arg("name"),
        py::arg("version"), py::arg("kind"), py::arg("description"), py::arg("controller"));
  m.def("run_request", &vsgrasp::python::run_request, py::arg("fields"));
  m.def("train_request", &vsgrasp::python::train_request, py::arg("fields"));
  m.def("bench_request", &vsgrasp::python::bench_request, py::arg("fields"));
  vsgrasp::python::bind_env(m);
  vsgrasp::python::install_fork_hooks();
}
