#include "runs/closed_loop_factory.h"

#include "runs/ibvs_episode_controller.h"
#include "runs/scenario_error.h"

namespace vsgrasp::runs {

std::vector<std::string> closed_loop_controllers() { return {"ibvs", "firl"}; }

std::unique_ptr<EpisodeController> make_closed_loop_controller(
    const std::string& name, const Scenario& scenario, const RunOptions& options,
    const control::ArmKinematics& arm, const render::Intrinsics& intrinsics, const FirlResources* firl,
    std::uint64_t episode_seed) {
  if (name == "ibvs") return std::make_unique<IbvsEpisodeController>(scenario, options, arm, intrinsics);
  if (name == "firl") {
    if (!firl) throw std::logic_error("make_closed_loop_controller: firl needs its weights (FirlResources)");
    return std::make_unique<FirlEpisodeController>(scenario, options, arm, intrinsics, *firl, episode_seed);
  }
  throw ScenarioError("--controller " + name +
                      ": no such closed-loop controller in this build (available: ibvs, firl)");
}

}  // namespace vsgrasp::runs
