// The registry of controller kinds: one table that `run`, `sweep`, the manifest, the summary and the
// episode loop read, so that no code switches on a controller's name. A kind is one file in
// runs/controllers/kinds/ defining `ControllerKind controller_kind_<file name>()`; the build lists every
// file there (docs/architecture.md, "Adding a controller").
#pragma once

#include <any>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "common/pinhole_camera.h"
#include "control/arm_kinematics.h"
#include "runs/controllers/episode_controller.h"
#include "runs/scenario/run_options.h"
#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {

/// What a kind gets to build the controller of one episode.
struct ControllerContext {
  const Scenario& scenario;
  const RunOptions& options;
  const control::ArmKinematics& arm;
  const PinholeIntrinsics& intrinsics;
  std::uint64_t episode_seed;
  /// What the kind's prepare_batch() made once for the batch (e.g. the weights every episode starts
  /// from); empty when the kind has no prepare_batch.
  const std::any& batch;
};

struct ControllerKind {
  std::string name;         // the value of --controller
  std::string description;  // one line for --help and the docs
  std::string version;      // the controller's own version (manifest identity); "" = the tool's version
  int listing_order = 0;    // position in lists of the kinds (help, error messages)

  /// The one kind allowed to read the simulator's ground truth (an upper bound, docs/design.md §1) sets
  /// make_ground_truth; every other kind sets make and sees perception output only.
  std::function<std::unique_ptr<EpisodeController>(const ControllerContext&)> make;
  std::function<std::unique_ptr<GroundTruthController>(const ControllerContext&)> make_ground_truth;

  bool uses_predictor = true;        // --predictor applies (the summary names it)
  bool servo_stage = false;          // servoes through the grasp stage: `vsgrasp record` records its frames
  bool takes_learner_flags = false;  // --weights, --freeze and --rule apply
  /// Registered by a program at run time (register_controller_kind), not shipped: its commands are checked
  /// (finite, within Table 1) and its exceptions end the episode as controller_error.
  bool user_supplied = false;

  /// Once per batch, before anything is written: loads and checks what the episodes share; throws
  /// ScenarioError (exit 2) naming the file and the fix. Optional.
  std::function<std::any(const Scenario&, const RunOptions&, std::uint64_t base_seed)> prepare_batch;
  /// Input files of the kind as (flag, path), checked to lie outside the output folder. Optional.
  std::function<std::vector<std::pair<std::string, std::string>>(const Scenario&, const RunOptions&)>
      input_files;
  /// Adds the kind's settings that change results to the run identity (manifest.json; --resume compares
  /// it). Optional.
  std::function<void(const Scenario&, const RunOptions&, nlohmann::ordered_json&)> add_identity;
  /// Adds the kind's settings to the head of summary.json. Optional.
  std::function<void(const Scenario&, const RunOptions&, nlohmann::ordered_json&)> add_summary_header;
  /// Adds the kind's batch figures (from its episodes' results.jsonl lines) to summary.json. Optional.
  std::function<void(const std::vector<nlohmann::ordered_json>&, nlohmann::ordered_json&)> add_summary;
};

/// Every kind of this build, in listing order, then the kinds the program registered.
const std::deque<ControllerKind>& controller_kinds();
/// Adds a program's own kind (a user's controller) after the shipped ones; call it before the run's
/// options are parsed. A program's kind of the same name is replaced. Throws ScenarioError for a shipped
/// kind's name or one that is not a plain lower-case word.
void register_controller_kind(ControllerKind kind);
/// The names of controller_kinds(), in listing order.
std::vector<std::string> controller_names();
/// The kind called `name`; throws ScenarioError "--controller NAME: not available (available: ...)".
const ControllerKind& controller_kind(const std::string& name);
/// The kind called `name`, or nullptr (a folder written by a build with other kinds).
const ControllerKind* find_controller_kind(const std::string& name);

/// The kinds that take --weights, --freeze and --rule, as "a" or "a or b".
std::string kinds_taking_learner_flags();
/// Throws ScenarioError when --weights, --freeze or --rule is given to a kind that does not take them.
void check_learner_flags(const ControllerKind& kind, const RunOptions& options);

/// The kinds' table, made by the build from runs/controllers/kinds/*.cpp (controller_kind_table.cpp).
std::vector<ControllerKind> all_controller_kinds();

}  // namespace vsgrasp::runs
