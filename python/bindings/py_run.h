// vsgrasp.run's and vsgrasp.train's engine: a dict of typed fields (python/vsgrasp/batches.py checks their
// names and types) mapped onto the library's RunRequest / TrainRequest, the batch or training run in this
// process (with jobs > 1: forked workers, CPython's fork protocol around each fork), and its summary and
// folder back.
#pragma once

#include <pybind11/pybind11.h>

namespace vsgrasp::python {

namespace py = pybind11;

/// Runs the batch; returns (summary.json as a dict, the run folder). Raises ValueError for bad input
/// (naming the field, key or value), RuntimeError for a failure, KeyboardInterrupt when interrupted.
py::tuple run_request(const py::dict& fields);

/// Runs (or resumes) the training; returns (summary.json as a dict, the training's folder), raising as
/// run_request does.
py::tuple train_request(const py::dict& fields);

/// Runs (or resumes) a bench; returns (bench.json as a dict, or None for one shard of several, the bench
/// folder), raising as run_request does.
py::tuple bench_request(const py::dict& fields);
/// The fork protocol of the host interpreter around each worker's fork.
void install_fork_hooks();

}  // namespace vsgrasp::python
