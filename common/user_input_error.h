// The mark of every error that means "bad input from the user" (a file, key, value or flag): the CLI
// catches this one type and exits 2 with the message; every other failure exits 1. A mix-in beside the
// error's own std:: base (UrdfError: runtime_error, ScenarioError: invalid_argument, ...), so existing
// catches keep working and std::exception stays an unambiguous base.
#pragma once

#include <exception>

namespace vsgrasp {

class UserInputError {
 public:
  virtual ~UserInputError() = default;
  /// The message of the std::exception this mix-in is part of.
  const char* message() const noexcept {
    const auto* e = dynamic_cast<const std::exception*>(this);
    return e ? e->what() : "bad input";
  }
};

}  // namespace vsgrasp
