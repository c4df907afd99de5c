// `vsgrasp fig6 --curve learning_curve.csv --out fig6.png`: the paper's Fig. 6 from a training's curve.
#pragma once

#include <CLI/CLI.hpp>

namespace vsgrasp::runs {

void add_fig6_command(CLI::App& app);

}  // namespace vsgrasp::runs
