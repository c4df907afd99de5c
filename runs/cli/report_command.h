// `vsgrasp report DIR`: DIR/report.html and DIR/report_files/ from a bench folder (docs/bench.md), written
// by the Python script <assets>/report/make_report.py, whose exit status the command returns.
#pragma once

namespace CLI {
class App;
}

namespace vsgrasp::runs {

void add_report_command(CLI::App& app);

}  // namespace vsgrasp::runs
