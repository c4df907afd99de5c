// The resolved scenario as text: every key with the value a run used, in the reader's order. It loads
// back to the same scenario (a test checks it), and its hash identifies a configuration in manifests,
// merges and resumes.
#pragma once

#include <string>

#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {

/// YAML of scenario.resolved (block style, intervals as {min, max}, numbers in shortest round-trip form).
std::string scenario_yaml(const Scenario& scenario);

/// FNV-1a 64 of scenario_yaml(), 16 hex digits.
std::string scenario_hash(const Scenario& scenario);

}  // namespace vsgrasp::runs
