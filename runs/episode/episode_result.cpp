#include "runs/episode/episode_result.h"

namespace vsgrasp::runs {

nlohmann::ordered_json to_json(const EpisodeResult& r) {
  nlohmann::ordered_json j;
  j["episode"] = r.episode;
  j["seed"] = r.seed;
  j["success"] = r.success();
  j["outcome"] = to_string(r.outcome);
  j["reason"] = r.reason;
  j["sim_time_s"] = r.sim_time_s;
  j["time_to_grasp_s"] =
      r.time_to_grasp_s < 0 ? nlohmann::ordered_json() : nlohmann::ordered_json(r.time_to_grasp_s);
  j["max_slip_m"] = r.max_slip_m;
  for (const auto& [key, value] : r.extra.items()) j[key] = value;
  return j;
}

}  // namespace vsgrasp::runs
