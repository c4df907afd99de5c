// CLI11 validators shared by the subcommands.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace vsgrasp::runs {

/// A number that is finite (CLI11 reads "nan" and "inf" as doubles; ranges do not catch NaN).
inline const CLI::Validator kFiniteNumber(
    [](std::string& text) -> std::string {
      try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size() && std::isfinite(v)) return "";
      } catch (const std::exception&) {
      }
      return "'" + text + "' is not a finite number";
    },
    "FINITE");

}  // namespace vsgrasp::runs
