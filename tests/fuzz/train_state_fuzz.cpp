// An interrupted training as `vsgrasp train ... --resume` reads it: DIR.partial/train_state.json (part 1 of
// the input), learning_curve.csv (2), results.jsonl (3) and the weights file the state names (4, at
// checkpoints/after_episode_0001.weights), checked against the training's configuration, cut back to the
// checkpoint, and the learner and learning curve restored from it. The seed input, made by this program
// (VSGRASP_FUZZ_WRITE_SEED), is a 4-episode srv training checkpointed after its second episode.
#include <fstream>
#include <iterator>

#include "common/assets_dir.h"
#include "learning/weights_file.h"
#include "runs/batch/run_folder.h"
#include "runs/batch/training_checkpoint.h"
#include "runs/controllers/firl_settings.h"
#include "runs/report/learning_curve.h"
#include "runs/scenario/scenario.h"
#include "tests/fuzz/fuzz_support.h"

using namespace vsgrasp;
namespace fs = std::filesystem;

namespace {

constexpr int kEpisodes = 4;
constexpr const char* kWeights = "checkpoints/after_episode_0001.weights";

struct Training {
  runs::Scenario scenario = runs::load_scenario(assets_dir() + "/scenarios/paper.yaml");
  runs::RunOptions options = [] {
    runs::RunOptions o;
    o.controller = "firl";
    o.rule = "srv";
    return o;
  }();
  nlohmann::ordered_json identity = {
      {"rule", "srv"}, {"episodes", kEpisodes}, {"seed", 1}, {"binary_hash", runs::binary_hash()}};
  runs::FolderConfiguration configuration() const { return {identity, runs::Shard{}, scenario.resolved}; }
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string seed_input(const Training& t) {
  const fs::path dir = fuzz::fresh_scratch_dir() / "train";
  runs::RunFolder folder =
      runs::open_run_folder({dir.string(), false, false}, runs::training_kind(), t.configuration());
  auto checkpoint = runs::TrainingCheckpoint::start(folder, t.configuration(), runs::learning_curve_header());
  const auto weights = runs::initial_firl_weights(t.scenario, t.options, 1);
  for (int e = 0; e < 2; ++e)
    checkpoint.record_episode(
        e,
        runs::learning_curve_rows({{e, {2LL * e + 1, 0.02, 12.5, -0.5, 0.1, 0.15, 0.3}},
                                   {e, {2LL * e + 2, 0.04, 11.5, -1.0, 0.2, 0.15, 0.3}}}),
        "{\"episode\":" + std::to_string(e) + ",\"success\":true}\n",
        [&](const fs::path& p) { learning::save_weights(weights, p.string()); }, 1.5 * (e + 1));
  const fs::path s = folder.staging_dir();
  return fuzz::join_parts({read_text(s / "train_state.json"), read_text(s / "learning_curve.csv"),
                           read_text(s / "results.jsonl"), read_text(s / kWeights)});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Training t;
  fuzz::write_seed_if_asked([] { return seed_input(t); });
  const auto parts = fuzz::split_parts(fuzz::as_text(data, size), 4);
  const fs::path dir = fuzz::fresh_scratch_dir() / "train";
  const fs::path staging = dir.string() + ".partial";
  fuzz::write_file(staging / "train_state.json", parts[0]);
  fuzz::write_file(staging / "learning_curve.csv", parts[1]);
  fuzz::write_file(staging / "results.jsonl", parts[2]);
  fuzz::write_file(staging / kWeights, parts[3]);
  fuzz::accept_or_refuse([&] {
    runs::RunFolder folder =
        runs::open_run_folder({dir.string(), false, true}, runs::training_kind(), t.configuration());
    if (folder.state() != runs::RunFolder::State::kResumed) return;
    const auto checkpoint = runs::TrainingCheckpoint::resume(folder, t.configuration(), kEpisodes);
    auto learner = runs::make_firl_learner(t.scenario, t.options, 1);
    const std::string weights = checkpoint.weights_path().string();
    if (!weights.empty()) learning::apply_weights(learning::load_weights(weights), *learner, weights);
    (void)runs::read_learning_curve(checkpoint.curve_path());
  });
  return 0;
}
