// The phases every grasping controller goes through (acquire/approach -> descend -> close -> lift -> hold).
#pragma once

#include <string>

#include "common/enum_names.h"

namespace vsgrasp::control {

enum class GraspPhase { kApproach, kDescend, kClose, kLift, kHold, kDone };

inline constexpr EnumNames<GraspPhase, 6> kGraspPhaseNames{"grasp phase",
                                                           {{{GraspPhase::kApproach, "approach"},
                                                             {GraspPhase::kDescend, "descend"},
                                                             {GraspPhase::kClose, "close"},
                                                             {GraspPhase::kLift, "lift"},
                                                             {GraspPhase::kHold, "hold"},
                                                             {GraspPhase::kDone, "done"}}}};

inline std::string to_string(GraspPhase phase) { return to_name(kGraspPhaseNames, phase); }

}  // namespace vsgrasp::control
