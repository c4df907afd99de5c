// The key table (runs/scenario/scenario_keys.h) as text: `vsgrasp config --keys` (one aligned line a key)
// and the generated key reference of docs/scenarios.md (markdown tables between marker lines). Defaults
// are the built-in scenario's values; "set by" names the shipped scenarios (assets/scenarios) that set a key.
#pragma once

#include <string>

namespace vsgrasp::runs {

/// One line a key: key, type, unit, default, allowed values, meaning, in aligned columns.
std::string scenario_keys_text();

/// Each generated group of the reference (main, controller, firl) as a markdown table between its markers.
std::string scenario_keys_markdown();

/// `doc` (the text of docs/scenarios.md) with every generated block rewritten from the table; the text
/// outside the markers is kept as it is. Throws ScenarioError (exit 2) for a block without
/// its end marker or of an unknown group, naming `doc_name` and the line.
std::string with_generated_key_reference(const std::string& doc, const std::string& doc_name);

}  // namespace vsgrasp::runs
