#include "runs/cli/report_command.h"

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "runs/cli/python_script.h"

namespace vsgrasp::runs {
namespace {

constexpr const char* kPythonHint =
    "install the Debian packages python3 and python3-jinja2 (apt-get install python3 python3-jinja2)";

}  // namespace

void add_report_command(CLI::App& app) {
  auto folder = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "write DIR/report.html (and DIR/report_files/) from a bench folder: scores, heat map, profiles, "
      "paired comparisons, failure modes, example episodes; static files that open from disk");
  cmd->add_option("folder", *folder, "the bench folder (vsgrasp bench --out DIR)")->required();
  cmd->callback([folder] {
    const int status = run_python_script("report/make_report.py", {*folder}, kPythonHint);
    if (status != 0) throw CLI::RuntimeError(status);  // the script has said why; its status is ours
  });
}

}  // namespace vsgrasp::runs
