// `--controller firl`: the paper's FIRL-DRNN learner servoing in the grasp stage (docs/firl.md). Every
// episode of a run starts from the same weights (prepared once per batch) and learns on-line within it.
#include <any>
#include <memory>
#include <stdexcept>

#include "common/provenance.h"
#include "runs/controllers/controller_registry.h"
#include "runs/controllers/firl_episode_controller.h"
#include "runs/controllers/firl_settings.h"
#include "runs/controllers/servo_summary.h"
#include "runs/report/summary_statistics.h"

namespace vsgrasp::runs {
namespace {

using Json = nlohmann::ordered_json;

void add_firl_identity(const Scenario& scenario, const RunOptions& options, Json& j) {
  const std::string weights = firl_weights_path(scenario, options);
  j["rule"] = firl_rule(scenario, options);
  j["weights"] = weights;
  j["weights_hash"] = weights == "untrained" ? "" : file_hash(weights);
  j["freeze"] = options.freeze;
  j["critic_hash"] = file_hash(firl_critic_path());
}

void add_firl_summary_header(const Scenario& scenario, const RunOptions& options, Json& j) {
  j["rule"] = firl_rule(scenario, options);
  j["weights"] = firl_weights_path(scenario, options);
  j["frozen"] = options.freeze;
}

// the servo's figures, then the share of servoing frames the net commanded
void add_firl_summary(const std::vector<Json>& results, Json& j) {
  add_servo_summary(results, j);
  std::vector<double> shares;
  for (const auto& r : results)
    if (r.contains("net_share") && r.value("servo_frames", 0) > 0)
      shares.push_back(r["net_share"].get<double>());
  j["median_net_share"] = median_json(shares);
}

}  // namespace

ControllerKind controller_kind_firl() {
  ControllerKind k;
  k.name = "firl";
  k.description = "the paper's FIRL-DRNN learner (shipped weights, learning on-line; --freeze: frozen)";
  k.listing_order = 2;
  k.takes_learner_flags = true;
  k.servo_stage = true;
  k.prepare_batch = [](const Scenario& scenario, const RunOptions& options, std::uint64_t seed) {
    FirlResources firl;
    firl.initial = initial_firl_weights(scenario, options, seed);  // exit 2 on a bad file
    return std::any(firl);
  };
  k.input_files = [](const Scenario& scenario, const RunOptions& options) {
    return std::vector<std::pair<std::string, std::string>>{
        {"--weights", options.weights != "untrained" ? firl_weights_path(scenario, options) : ""}};
  };
  k.add_identity = add_firl_identity;
  k.add_summary_header = add_firl_summary_header;
  k.add_summary = add_firl_summary;
  k.make = [](const ControllerContext& c) -> std::unique_ptr<EpisodeController> {
    const auto* firl = std::any_cast<FirlResources>(&c.batch);
    if (!firl) throw std::logic_error("controller firl: the batch holds no FirlResources (prepare_batch)");
    return std::make_unique<FirlEpisodeController>(c.scenario, c.options, c.arm, c.intrinsics, *firl,
                                                   c.episode_seed);
  };
  return k;
}

}  // namespace vsgrasp::runs
