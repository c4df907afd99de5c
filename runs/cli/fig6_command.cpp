// `vsgrasp fig6`: re-draws the paper's Fig. 6 from a training's learning_curve.csv (e.g. of a shipped
// training) and prints its first/last 10 % mean e.
#include "runs/cli/fig6_command.h"

#include <iostream>
#include <memory>
#include <utility>

#include "runs/batch/output_paths.h"
#include "runs/cli/cli_checks.h"
#include "runs/report/learning_curve.h"
#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {

void add_fig6_command(CLI::App& app) {
  auto plot = std::make_shared<std::pair<std::string, std::string>>();
  auto title = std::make_shared<std::string>("FIRL-DRNN training (paper Fig. 6)");
  CLI::App* fig6 = app.add_subcommand("fig6", "draw the paper's Fig. 6 from a training's learning_curve.csv");
  fig6->add_option("--curve", plot->first, "learning_curve.csv of `vsgrasp train`")
      ->required()
      ->check(kInputFile);
  fig6->add_option("--out", plot->second, "PNG to write")->required();
  fig6->add_option("--title", *title, "chart title")->capture_default_str();
  fig6->callback([plot, title] {
    const std::vector<CurveRow> rows = read_learning_curve(plot->first);  // CurveFileError: exit 2
    if (rows.empty()) throw ScenarioError(plot->first + ": no learning steps in it");
    check_not_the_input(plot->second, "--out", plot->first, "--curve");
    prepare_output_file(plot->second, "--out");
    write_fig6(rows, plot->second, *title);
    const CurveFigures f = curve_figures(rows);
    std::cerr << "vsgrasp fig6: " << f.steps << " steps, mean e first 10 % " << f.first_mean_err_px
              << " px, last 10 % " << f.last_mean_err_px << " px (ratio " << f.ratio << ") -> "
              << plot->second << "\n";
  });
}

}  // namespace vsgrasp::runs
