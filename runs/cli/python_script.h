// The Python scripts a subcommand runs (<assets>/report/make_report.py, <assets>/record/write_demos.py):
// Debian's python3 found as the packages it needs (python3-jinja2, python3-h5py) are, the script run with
// our stdin, stdout and stderr, its exit status returned.
#pragma once

#include <string>
#include <vector>

namespace vsgrasp::runs {

/// Runs `python <assets>/<script> args...` (an argv array, no shell; the child gets an empty signal mask
/// and SIGPIPE's default action). The interpreter: $VSGRASP_REPORT_PYTHON when set, else /usr/bin/python3,
/// else python3 in PATH. Returns its exit status (128 + n when killed by signal n); throws
/// std::runtime_error naming the script or `install_hint` when the script or python3 is missing.
int run_python_script(const std::string& script, const std::vector<std::string>& args,
                      const std::string& install_hint);

}  // namespace vsgrasp::runs
