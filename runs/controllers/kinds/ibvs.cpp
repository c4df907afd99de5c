// `--controller ibvs`: the classical image-Jacobian servo in the grasp stage, from perception only.
#include <memory>

#include "runs/controllers/controller_registry.h"
#include "runs/controllers/ibvs_episode_controller.h"
#include "runs/controllers/servo_summary.h"

namespace vsgrasp::runs {

ControllerKind controller_kind_ibvs() {
  ControllerKind k;
  k.name = "ibvs";
  k.description = "image-Jacobian servo (Kalman feed-forward; --predictor none: the plain law)";
  k.listing_order = 1;
  k.make = [](const ControllerContext& c) {
    return std::make_unique<IbvsEpisodeController>(c.scenario, c.options, c.arm, c.intrinsics);
  };
  k.add_summary = add_servo_summary;
  k.servo_stage = true;
  return k;
}

}  // namespace vsgrasp::runs
