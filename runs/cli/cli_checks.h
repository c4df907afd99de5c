// CLI11 validators shared by the subcommands.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

#include "runs/study/run_request.h"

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

/// A path or name that must not be empty (CLI11 takes --out '' as given and empty).
inline const CLI::Validator kNonEmpty(
    [](std::string& text) -> std::string { return text.empty() ? "an empty value is not allowed here" : ""; },
    "NONEMPTY");

/// An input file (scenario, weights, URDF, learning curve, rules): see input_file_problem().
inline const CLI::Validator kInputFile([](std::string& path) { return input_file_problem(path); }, "FILE");

/// --weights: an input file or the word `untrained`.
inline const CLI::Validator kWeightsFile(
    [](std::string& path) { return path == "untrained" ? std::string() : input_file_problem(path); },
    "FILE|untrained");

/// A seed: a whole number 0 … 2^64 − 1, written in decimal digits (CLI11's NonNegativeNumber would print
/// the largest double as its range).
inline const CLI::Validator kSeed(
    [](std::string& text) -> std::string {
      const bool digits =
          !text.empty() && text.size() <= 20 && text.find_first_not_of("0123456789") == std::string::npos;
      if (digits && (text.size() < 20 || text <= "18446744073709551615")) return "";
      return "'" + text + "' is not a seed: give a whole number from 0 to 18446744073709551615";
    },
    "SEED");

}  // namespace vsgrasp::runs
