// Every scenario key in one table: its dotted name, type, unit, allowed range or values and meaning. The
// scenario reader validates from it (runs/scenario/scenario_section.h), `vsgrasp config --keys` lists it
// and the key reference of docs/scenarios.md is generated from it. A key's default is not written here:
// it is the built-in scenario's value (the structs of scenario.h), read back from its resolved tree.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace vsgrasp::runs {

enum class KeyType {
  kNumber,         // a float in [lo, hi]
  kInteger,        // a whole number in [lo, hi]
  kBoolean,        // true or false
  kChoice,         // one of `choices`
  kName,           // a folder name: 1-100 of letters, digits and . _ + - (not "." or "..")
  kInterval,       // a number or {min, max}, both in [lo, hi]: drawn per episode
  kNumbers,        // a list of `count` floats, each in [lo, hi]
  kNumbersOrWord,  // `word` or a list of `count` floats, each in [lo, hi]
};

struct ScenarioKey {
  std::string key;  // dotted: motion.speed_mps
  KeyType type = KeyType::kNumber;
  std::string unit;  // "" when the value has none
  double lo = 0, hi = 0;
  std::vector<std::string> choices;
  std::size_t count = 0;
  std::string word;
  std::string meaning;  // one line, plain text
  /// More for the reference in docs/scenarios.md (markdown), after the meaning.
  std::string note;
  /// A constraint on the value beyond its range, checked elsewhere (another key, the arm), markdown.
  std::string constraint;
  /// The default where the built-in scenario leaves the key unset (it then depends on another key).
  std::string unset_default;

  ScenarioKey&& with_note(std::string text) && {
    note = std::move(text);
    return std::move(*this);
  }
  ScenarioKey&& with_constraint(std::string text) && {
    constraint = std::move(text);
    return std::move(*this);
  }
  ScenarioKey&& unset_by_default(std::string text) && {
    unset_default = std::move(text);
    return std::move(*this);
  }
};

/// Every scenario key, in the order the reader reads them.
const std::vector<ScenarioKey>& scenario_keys();

/// The entry of a dotted key; throws std::logic_error for a key the table lacks (a reader bug).
const ScenarioKey& scenario_key(const std::string& dotted);

/// "float", "int", "bool", "choice", "name", "interval", "3 floats", "3 floats or 'same'".
std::string type_text(const ScenarioKey& key);

/// What a value may be, from the table: "[0, 0.2]", "line, accel, circle", "true, false", ...
std::string allowed_text(const ScenarioKey& key);

}  // namespace vsgrasp::runs
