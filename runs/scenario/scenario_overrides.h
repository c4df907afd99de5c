// `--set KEY=VALUE` on the command line: one scenario key replaced before the scenario is read, so
// that every check of the file applies to it and the resolved scenario shows it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {

/// Splits "motion.speed_mps=0.02" at the first '='. Throws ScenarioError naming the text and the form.
ScenarioOverride parse_override(const std::string& text);

/// Sets the dotted key in `tree` (sections created as needed) to the value parsed as YAML (so
/// `{min: 0.01, max: 0.02}` works). Throws ScenarioError when a section on the path is a value or the
/// value is not YAML. Unknown keys are caught later by the reader, like unknown keys in a file.
void apply_override(YAML::Node& tree, const ScenarioOverride& override_);

}  // namespace vsgrasp::runs
