// Strict URDF reading beyond urdfdom: every message urdfdom logs at error level while parsing (it logs and
// drops an element it cannot parse, e.g. a collision <box size="0.12 inf 0.04"/>, and carries on) is caught,
// and every number of the model is checked finite and within a plausible range. Both make the URDF an
// error (sim::UrdfError, exit 2) naming the link or joint and the value.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/urdf_model.h"

namespace vsgrasp::sim {

/// While alive, console_bridge messages at error level and above are collected instead of printed.
class UrdfdomErrorCapture {
 public:
  UrdfdomErrorCapture();
  ~UrdfdomErrorCapture();
  UrdfdomErrorCapture(const UrdfdomErrorCapture&) = delete;
  UrdfdomErrorCapture& operator=(const UrdfdomErrorCapture&) = delete;
  const std::vector<std::string>& errors() const;

 private:
  struct Handler;
  std::unique_ptr<Handler> handler_;
};

/// Plausible-range checks of a parsed model (lengths, masses, inertias, limits, damping, friction);
/// throws UrdfError "URDF '<source>': link|joint '<name>': <what> = <value> (allowed ...)".
void check_model_values(const RobotModel& model, const std::string& source);

}  // namespace vsgrasp::sim
