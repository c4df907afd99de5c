// The one joint count: the RV-M2 has 5 arm joints (J1 waist .. J5 wrist roll; the jaws are not counted).
// sim::World::kNumArmJoints and control::kNumArmJoints are this value.
#pragma once

namespace vsgrasp {

inline constexpr int kNumArmJoints = 5;

}  // namespace vsgrasp
