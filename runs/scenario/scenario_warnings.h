// Settings that run but cannot do what a user likely wants: said on stderr before a run (never refused,
// since a researcher may want to measure exactly that).
#pragma once

#include <string>
#include <vector>

#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {

/// One line per such setting, naming the key, what happens and where it is measured.
std::vector<std::string> scenario_warnings(const Scenario& scenario);

/// Prints scenario_warnings() to stderr as "vsgrasp: warning: SOURCE: ...".
void warn_about(const Scenario& scenario);

}  // namespace vsgrasp::runs
