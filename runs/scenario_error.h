// The error type for bad user input to `vsgrasp run` (scenario files, flags): exit code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace vsgrasp::runs {

/// Bad scenario or command-line input. The message names the file, the key and the allowed values.
class ScenarioError : public std::invalid_argument {
 public:
  explicit ScenarioError(const std::string& message) : std::invalid_argument(message) {}
};

}  // namespace vsgrasp::runs
