// The error type for bad user input to `vsgrasp run` (scenario files, flags): exit code 2.
#pragma once

#include <stdexcept>
#include <string>
#include "common/user_input_error.h"

namespace vsgrasp::runs {

/// Bad scenario or command-line input. The message names the file, the key and the allowed values.
class ScenarioError : public std::invalid_argument, public UserInputError {
 public:
  explicit ScenarioError(const std::string& message) : std::invalid_argument(message) {}
};

}  // namespace vsgrasp::runs
