// What a controller may see each camera frame (docs/design.md §1, the testbed's hard rule): the corners
// perception found in the rendered image and the robot's own joint readings. Nothing else - in particular
// no cube pose, no true corner projections, no contacts. control/test/controller_input_test.cpp checks
// these member lists at compile time.
#pragma once

#include "control/arm_types.h"
#include "perception/corner_measurement.h"

namespace vsgrasp::control {

/// The arm's own joint readings (encoders), rad and rad/s, in the URDF/Table 1 convention.
struct JointState {
  double time_s = 0.0;
  Vector5d q_rad = Vector5d::Zero();
  Vector5d qdot_radps = Vector5d::Zero();
};

/// One camera frame's input to a controller: perceived corners + joint readings, nothing more.
struct ControllerInput {
  perception::CornerMeasurement corners;
  JointState joints;
};

}  // namespace vsgrasp::control
