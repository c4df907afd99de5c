#pragma once
/// \file
/// `vsgrasp critic --rules FILE --grid N --out FILE.csv`: evaluates the FIRL fuzzy critic on an N×N grid
/// over its two inputs' ranges and writes a CSV (header = the FLL input names and the output name,
/// e.g. `e,de,r`; one row per point, first input outer) and a PNG heat map beside it (FILE.png).
#include <string>

namespace CLI {
class App;
}

namespace vsgrasp::runs {

struct CriticSurfaceOptions {
  std::string rules_path;  ///< FLL file with 2 inputs and 1 output
  int grid = 50;  ///< N ≥ 2 points per input, endpoints included: x_i = min + i (max − min)/(N − 1)
  std::string out_csv;  ///< CSV path; the PNG goes to the same path with extension .png
};

/// The PNG path for a CSV path: ".csv" replaced by ".png" (or ".png" appended).
std::string critic_png_path(const std::string& out_csv);

/// Evaluates and writes both files atomically (temporary files, renamed only when both are written).
/// Throws learning::FllError for a missing or malformed rules file, std::invalid_argument for grid < 2 or
/// a critic without exactly 2 inputs, std::runtime_error naming the path when an output cannot be written.
void write_critic_surface(const CriticSurfaceOptions& options);

/// Registers the `critic` subcommand on `app`; its callback calls write_critic_surface (exceptions
/// propagate to the caller's handler). Argument errors (missing file, grid < 2) are CLI11 validation
/// errors.
void add_critic_command(CLI::App& app);

}  // namespace vsgrasp::runs
