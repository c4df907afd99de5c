#include "python/bindings/py_run.h"

#include <csignal>

#include "common/user_input_error.h"
#include "python/bindings/convert.h"
#include "python/bindings/py_controllers.h"
#include "runs/batch/fork_hooks.h"
#include "runs/cli/run_request.h"
#include "runs/controllers/episode_controller.h"

namespace vsgrasp::python {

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

py::object run_flags(const std::vector<std::string>& flags) {
  try {
    const runs::RunRequest request = runs::parse_run_request(flags);
    return json_to_python(runs::run_batch(request));
  } catch (const runs::RunInterrupted&) {
    if (restore_pending_interrupt()) throw py::error_already_set();
    throw;
  } catch (const UserInputError& e) {
    throw py::value_error(e.message());
  }
}

}  // namespace vsgrasp::python
