// Opening a run's output folder for a new, resumed or already finished run, so that a folder never
// mixes two configurations: DIR.partial/ (in progress) or DIR/ (complete) with a manifest.json whose
// identity and shard must equal this command's before anything in it is kept.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runs/batch/run_manifest.h"
#include "runs/batch/run_output.h"
#include "runs/batch/shard.h"

namespace vsgrasp::runs {

struct RunFolder {
  RunOutput output;
  std::vector<std::string> lines;            // results.jsonl lines kept from the interrupted run (whole ones)
  bool already_complete = false;             // --resume of a finished run of this configuration
  nlohmann::ordered_json previous_manifest;  // of the interrupted run; null for a new one

  /// New run: creates DIR.partial (nothing is created before, so a run that cannot start leaves
  /// nothing) and writes manifest.json. Resumed run: appends this start to its manifest's "resumes" and
  /// refuses a different GL renderer (images, hence trajectories, could differ).
  void write_manifest(const ManifestInputs& inputs);
};

/// `resume` false: a new run (DIR or DIR.partial existing is an error naming --overwrite / --resume).
/// `resume` true: continues DIR.partial when its manifest matches (ScenarioError listing every difference
/// otherwise), keeping its whole results.jsonl lines and removing the unfinished episodes' folders; a
/// complete DIR of the same configuration gives already_complete; no folder: a new run. `scenario`: this
/// command's resolved scenario (Scenario::resolved), to name the keys behind a different scenario hash.
/// The refusals of open_run_folder alone (exit 2 naming the folder and the fix), without keeping,
/// removing or creating anything: `vsgrasp sweep` checks its points' folders before the first one runs.
void check_run_folder(const std::string& dir, bool overwrite, bool resume,
                      const nlohmann::ordered_json& identity, const Shard& shard,
                      const nlohmann::ordered_json& scenario);

RunFolder open_run_folder(const std::string& dir, bool overwrite, bool resume,
                          const nlohmann::ordered_json& identity, const Shard& shard,
                          const nlohmann::ordered_json& scenario, const std::vector<int>& episode_order);

}  // namespace vsgrasp::runs
