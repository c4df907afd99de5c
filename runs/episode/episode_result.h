// What one episode reports: outcome, timings and errors; written as one line of results.jsonl.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "runs/controllers/outcome.h"

namespace vsgrasp::runs {

struct EpisodeResult {
  int episode = 0;
  std::uint64_t seed = 0;
  EpisodeOutcome outcome = EpisodeOutcome::kTimeout;
  std::string reason;            // human-readable detail of the outcome
  double sim_time_s = 0;         // simulated time when the episode ended
  double time_to_grasp_s = -1;   // sim time when the jaws closed on the cube (-1: never)
  double max_slip_m = 0;         // worst cube-vs-hand motion during the hold
  double wall_s = 0;             // wall-clock time of the episode (not part of the determinism check)
  nlohmann::ordered_json extra;  // controller-specific figures (image errors, ...)
  /// Wall time per part of the episode (physics, render, perception, control, ...): timing.json only,
  /// never results.jsonl (not reproducible).
  nlohmann::ordered_json timing = nlohmann::ordered_json::object();

  bool success() const { return outcome == EpisodeOutcome::kSuccess; }
};

/// One results.jsonl object. Wall-clock time is left out so that the same seed gives the same bytes.
nlohmann::ordered_json to_json(const EpisodeResult& result);

}  // namespace vsgrasp::runs
