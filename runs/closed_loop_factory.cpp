#include "runs/closed_loop_factory.h"

#include "runs/ibvs_episode_controller.h"
#include "runs/scenario_error.h"

namespace vsgrasp::runs {

std::vector<std::string> closed_loop_controllers() { return {"ibvs"}; }

std::unique_ptr<EpisodeController> make_closed_loop_controller(const std::string& name,
                                                               const Scenario& scenario,
                                                               const RunOptions& options,
                                                               const control::ArmKinematics& arm,
                                                               const render::Intrinsics& intrinsics) {
  if (name == "ibvs") return std::make_unique<IbvsEpisodeController>(scenario, options, arm, intrinsics);
  throw ScenarioError("--controller " + name +
                      ": no such closed-loop controller in this build (available: ibvs)");
}

}  // namespace vsgrasp::runs
