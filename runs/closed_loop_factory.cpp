#include "runs/closed_loop_factory.h"

#include "runs/scenario_error.h"

namespace vsgrasp::runs {

std::vector<std::string> closed_loop_controllers() { return {}; }

std::unique_ptr<EpisodeController> make_closed_loop_controller(const std::string& name, const Scenario&,
                                                               const RunOptions&,
                                                               const control::ArmKinematics&,
                                                               const render::Intrinsics&) {
  throw ScenarioError("--controller " + name + ": no such closed-loop controller in this build");
}

}  // namespace vsgrasp::runs
