#include "python/bindings/py_run.h"

#include <pybind11/stl.h>

#include <csignal>
#include <functional>
#include <map>
#include <string>

#include "common/user_input_error.h"
#include "python/bindings/convert.h"
#include "python/bindings/py_controllers.h"
#include "runs/batch/fork_hooks.h"
#include "runs/bench/run_bench.h"
#include "runs/controllers/episode_controller.h"
#include "runs/study/run_batch.h"
#include "runs/study/training.h"

namespace vsgrasp::python {
namespace {

/// Python field name -> how it sets the request. A field that is None keeps the request's default.
template <typename Request>
using Setters = std::map<std::string, std::function<void(Request&, const py::handle&)>>;

template <typename T, typename Request, typename Field>
std::pair<std::string, std::function<void(Request&, const py::handle&)>> field(const char* name,
                                                                               Field Request::*member) {
  return {name, [member](Request& r, const py::handle& v) { r.*member = v.cast<T>(); }};
}

template <typename T>
std::pair<std::string, std::function<void(runs::RunRequest&, const py::handle&)>> option(
    const char* name, T runs::RunOptions::*member) {
  return {name, [member](runs::RunRequest& r, const py::handle& v) { r.options.*member = v.cast<T>(); }};
}

const Setters<runs::RunRequest>& run_setters() {
  using R = runs::RunRequest;
  static const Setters<R> setters = {
      field<std::string>("scenario", &R::scenario_file),
      field<std::vector<std::string>>("sets", &R::sets),
      field<std::string>("out", &R::out_dir),
      field<std::string>("resume", &R::resume_dir),
      field<bool>("overwrite", &R::overwrite),
      field<int>("episodes", &R::episodes),
      field<int>("first_episode", &R::first_episode),
      field<std::uint64_t>("seed", &R::seed),
      field<std::string>("urdf", &R::urdf_path),
      field<double>("speed_mps", &R::speed_mps),
      field<std::string>("shard", &R::shard),
      field<int>("jobs", &R::jobs),
      field<bool>("quiet", &R::quiet),
      option("controller", &runs::RunOptions::controller),
      option("predictor", &runs::RunOptions::predictor),
      option("frames", &runs::RunOptions::frames_every),
      option("video", &runs::RunOptions::video),
      option("log_steps", &runs::RunOptions::log_steps),
      option("fig7", &runs::RunOptions::fig7),
      option("rule", &runs::RunOptions::rule),
      option("weights", &runs::RunOptions::weights),
      option("freeze", &runs::RunOptions::freeze),
      option("record_servo", &runs::RunOptions::record_servo),
  };
  return setters;
}

const Setters<runs::BenchRequest>& bench_setters() {
  using R = runs::BenchRequest;
  static const Setters<R> setters = {
      field<std::string>("suite", &R::suite_file),
      field<std::vector<std::string>>("controllers", &R::controllers),
      field<std::string>("split", &R::split),
      field<int>("max_episodes", &R::max_episodes),
      field<std::string>("out", &R::out_dir),
      field<std::string>("resume", &R::resume_dir),
      field<bool>("overwrite", &R::overwrite),
      field<std::string>("shard", &R::shard),
      field<int>("jobs", &R::jobs),
      field<bool>("video", &R::video),
      field<bool>("quiet", &R::quiet),
  };
  return setters;
}

const Setters<runs::TrainRequest>& train_setters() {
  using R = runs::TrainRequest;
  static const Setters<R> setters = {
      field<std::string>("scenario", &R::scenario_file),
      field<std::vector<std::string>>("sets", &R::sets),
      field<std::string>("rule", &R::rule),
      field<int>("episodes", &R::episodes),
      field<std::uint64_t>("seed", &R::seed),
      field<std::string>("out", &R::out_dir),
      field<std::string>("init", &R::init_weights),
      field<bool>("resume", &R::resume),
      field<bool>("overwrite", &R::overwrite),
      field<int>("eval_every", &R::eval_every),
      field<int>("eval_episodes", &R::eval_episodes),
      field<std::uint64_t>("eval_seed", &R::eval_seed),
  };
  return setters;
}

template <typename Request>
Request request_from(const py::dict& fields, const Setters<Request>& setters) {
  Request request;
  for (const auto& [key, value] : fields) {
    const std::string name = py::str(key);
    const auto it = setters.find(name);
    if (it == setters.end()) throw py::type_error("unknown request field '" + name + "'");
    if (value.is_none()) continue;
    try {
      it->second(request, value);
    } catch (const py::cast_error&) {
      throw py::type_error(name + ": " + std::string(py::str(py::type::of(value).attr("__name__"))) +
                           " is not a value of this field's type");
    }
  }
  return request;
}

/// Runs `body`, turning the library's errors into Python's; (its JSON, its folder).
template <typename Body>
py::tuple run_translating(Body body) {
  try {
    const auto [json, folder] = body();
    return py::make_tuple(json_to_python(json), folder);
  } catch (const runs::RunInterrupted&) {
    if (restore_pending_interrupt()) throw py::error_already_set();
    throw;
  } catch (const UserInputError& e) {
    throw py::value_error(e.message());
  }
}

}  // namespace

void install_fork_hooks() {
  runs::ForkHooks hooks;
  hooks.before = [] { PyOS_BeforeFork(); };
  hooks.in_parent = [] { PyOS_AfterFork_Parent(); };
  hooks.in_child = [] {
    PyOS_AfterFork_Child();
    std::signal(SIGINT, SIG_DFL);  // Ctrl-C ends a worker at once, as the program's workers
  };
  hooks.on_signal = [] {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
  runs::set_fork_hooks(std::move(hooks));
}

py::tuple run_request(const py::dict& fields) {
  const runs::RunRequest request = request_from(fields, run_setters());
  return run_translating([&] {
    const runs::BatchResult r = runs::run_batch(request);
    return std::make_pair(r.summary, r.folder);
  });
}

py::tuple bench_request(const py::dict& fields) {
  const runs::BenchRequest request = request_from(fields, bench_setters());
  return run_translating([&] {
    const runs::BenchResult r = runs::run_bench(request);
    return std::make_pair(r.bench, r.folder);
  });
}

py::tuple train_request(const py::dict& fields) {
  const runs::TrainRequest request = request_from(fields, train_setters());
  return run_translating([&] {
    const runs::TrainResult r = runs::train(request);
    return std::make_pair(r.summary, r.folder);
  });
}

}  // namespace vsgrasp::python
