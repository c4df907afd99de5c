// `--controller still`: the null baseline. The arm holds the pose it starts in for the whole episode, and
// the gripper stays open. The judge must never award it a grasp, so every episode ends `timeout`. The
// camera still watches the cube pass, which gives perception figures without arm motion.
#include <memory>
#include <optional>

#include "runs/controllers/controller_registry.h"

namespace vsgrasp::runs {
namespace {

class StillController : public EpisodeController {
 public:
  ControlCommand update(const control::ControllerInput& input) override {
    if (!start_q_rad_) start_q_rad_ = input.joints.q_rad;  // the first reading: the home pose
    ControlCommand cmd;
    cmd.value = *start_q_rad_;
    return cmd;
  }
  GraspPhase phase() const override { return GraspPhase::kApproach; }
  double grasp_time_s() const override { return -1.0; }

 private:
  std::optional<control::Vector5d> start_q_rad_;
};

}  // namespace

ControllerKind controller_kind_still() {
  ControllerKind k;
  k.name = "still";
  k.description = "null baseline: holds the starting pose, never grasps (every episode ends timeout)";
  k.listing_order = 3;
  k.uses_predictor = false;
  k.make = [](const ControllerContext&) { return std::make_unique<StillController>(); };
  return k;
}

}  // namespace vsgrasp::runs
