// A servo law that replaces the image-Jacobian command of the grasp stage wherever the servo acts (track
// and visual descent): the FIRL-DRNN learner (runs/controllers/firl_servo.h). The grasp stage still runs the
// IbvsController every frame for the Kalman prediction, the corner-to-s* match and the face estimate; a
// ServoLaw reads that IbvsOutput (perception-derived only) and returns the joint-speed command.
#pragma once

#include <functional>
#include <string>

#include "control/arm_types.h"
#include "control/ibvs_controller.h"

namespace vsgrasp::control {

struct ServoCommand {
  enum class Kind {
    kCommand,   // qdot_radps comes from the law
    kFallback,  // the law gives up this frame (error beyond its range): the stage re-approaches (coarse)
    kDiverged,  // the law failed for good (learner diverged): the episode ends, `reason` says why
  };
  Kind kind = Kind::kCommand;
  Vector5d qdot_radps = Vector5d::Zero();
  std::string reason;
};

/// Sees every servo frame's figures and the command chosen on it (the law's or IBVS's): `vsgrasp record`.
using ServoObserver = std::function<void(const IbvsOutput& ibvs, double t_s, const ServoCommand& command)>;

class ServoLaw {
 public:
  virtual ~ServoLaw() = default;
  /// A servoing frame (track or visual descent) at time t_s with this frame's servo figures.
  virtual ServoCommand command(const IbvsOutput& ibvs, double t_s) = 0;
  /// A frame on which the stage does not servo: ends the current servo segment.
  virtual void pause(double t_s) = 0;
};

}  // namespace vsgrasp::control
