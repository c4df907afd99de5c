// vsgrasp.run's engine: `vsgrasp run`'s flags parsed as the command line would, the batch run in this
// process (with --jobs: forked workers, CPython's fork protocol around each fork), the summary back.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace vsgrasp::python {

namespace py = pybind11;

/// Runs the batch the flags describe; returns summary.json as a dict. Raises ValueError for bad input
/// (naming the flag, key or value), RuntimeError for a failure, KeyboardInterrupt when interrupted.
py::object run_flags(const std::vector<std::string>& flags);

/// The fork protocol of the host interpreter around each worker's fork.
void install_fork_hooks();

}  // namespace vsgrasp::python
