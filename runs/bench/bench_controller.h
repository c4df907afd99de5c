// One controller of a bench as `--controllers` names it: NAME[:OPTION]..., where an option is one of the
// learner's flags (rule=paper|srv, weights=PATH, freeze), predictor=none|kalman, or a scenario override
// KEY=VALUE of a dotted key (controller.variant=plain). The whole text is the controller's label in
// bench.json; its run folders are named from it.
#pragma once
#include <string>
#include <vector>

#include "runs/scenario/run_options.h"

namespace vsgrasp::runs {

struct BenchController {
  std::string label;              // the text as given
  std::string folder;             // the label with every character outside [A-Za-z0-9._+-] as '_'
  RunOptions options;             // controller, predictor, rule, weights, freeze
  std::vector<std::string> sets;  // scenario overrides, applied after the cell's own
};

/// Throws ScenarioError naming the text, the option and what it may be (an unknown controller lists the
/// available ones).
BenchController parse_bench_controller(const std::string& text);

/// A controller of a finished bench read back by its label (bench_manifest.json): the label and its folder
/// only, so a bench of a Python or plug-in controller merges in a `vsgrasp` that lacks the controller.
BenchController recorded_bench_controller(const std::string& label);

/// The list of --controllers (comma-separated, or repeated): each parsed, labels and folders unique.
std::vector<BenchController> parse_bench_controllers(const std::vector<std::string>& texts);

}  // namespace vsgrasp::runs
