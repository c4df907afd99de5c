// The phases every grasping controller goes through (acquire/approach -> descend -> close -> lift -> hold).
#pragma once

#include <string>

namespace vsgrasp::control {

enum class GraspPhase { kApproach, kDescend, kClose, kLift, kHold, kDone };

inline std::string to_string(GraspPhase phase) {
  switch (phase) {
    case GraspPhase::kApproach:
      return "approach";
    case GraspPhase::kDescend:
      return "descend";
    case GraspPhase::kClose:
      return "close";
    case GraspPhase::kLift:
      return "lift";
    case GraspPhase::kHold:
      return "hold";
    case GraspPhase::kDone:
      return "done";
  }
  return "unknown";
}

}  // namespace vsgrasp::control
