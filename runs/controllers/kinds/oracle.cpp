// `--controller oracle`: the upper bound that reads the cube's true pose and velocity (the only kind that
// may: make_ground_truth). The worked example of docs/architecture.md, "Adding a controller".
#include <memory>

#include "runs/controllers/controller_registry.h"
#include "runs/controllers/oracle_controller.h"

namespace vsgrasp::runs {
namespace {

class OracleKind : public GroundTruthController {
 public:
  OracleKind(const control::ArmKinematics& arm, const GraspSpec& grasp) : oracle_(arm, grasp) {}

  ControlCommand update(const GroundTruthObservation& truth, double dt_s) override {
    const OracleCommand o = oracle_.update(truth, dt_s);
    ControlCommand cmd;
    if (o.ik_failed) {
      cmd.failure = EpisodeOutcome::kUnreachable;
      cmd.failure_reason = o.ik_message;
      return cmd;
    }
    cmd.value = o.q_target_rad;
    cmd.close_gripper = o.close_gripper;
    return cmd;
  }
  GraspPhase phase() const override { return oracle_.phase(); }
  double grasp_time_s() const override { return oracle_.grasp_time_s(); }

 private:
  OracleController oracle_;
};

}  // namespace

ControllerKind controller_kind_oracle() {
  ControllerKind k;
  k.name = "oracle";
  k.description = "ground-truth upper bound: reads the cube's true pose and velocity";
  k.listing_order = 0;
  k.uses_predictor = false;
  k.make_ground_truth = [](const ControllerContext& c) {
    return std::make_unique<OracleKind>(c.arm, c.scenario.grasp);
  };
  return k;
}

}  // namespace vsgrasp::runs
