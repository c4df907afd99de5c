// An interrupted run folder as `vsgrasp run ... --resume DIR` reads it: DIR.partial/manifest.json (part 1
// of the input) and results.jsonl (part 2), checked against the run's configuration, then what the resumed
// run keeps of it. The run is 4 episodes of paper.yaml, seed 1; the seed input, made by this program
// (VSGRASP_FUZZ_WRITE_SEED), is such a folder with 2 finished episodes.
#include <fstream>
#include <iterator>

#include "common/assets_dir.h"
#include "runs/batch/results_log.h"
#include "runs/batch/run_folder.h"
#include "runs/scenario/scenario.h"
#include "tests/fuzz/fuzz_support.h"

using namespace vsgrasp;
namespace fs = std::filesystem;

namespace {

struct Run {
  runs::Scenario scenario = runs::load_scenario(assets_dir() + "/scenarios/paper.yaml");
  runs::RunOptions options;
  nlohmann::ordered_json identity = runs::run_identity(scenario, options, 1, 0, 4, "");
  runs::FolderConfiguration configuration() const { return {identity, runs::Shard{}, scenario.resolved}; }
};

std::string seed_input(const Run& run) {
  const fs::path dir = fuzz::fresh_scratch_dir() / "out";
  runs::RunFolder folder =
      runs::open_run_folder({dir.string(), false, false}, runs::run_kind(), run.configuration());
  folder.write_manifest({run.identity, nullptr, runs::Shard{}, &run.scenario, 1, nullptr, nullptr}, 0);
  std::ifstream manifest(folder.staging_dir() / "manifest.json");
  return fuzz::join_parts({std::string(std::istreambuf_iterator<char>(manifest), {}),
                           "{\"episode\":0,\"success\":true}\n{\"episode\":1,\"success\":false}\n"});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Run run;
  fuzz::write_seed_if_asked([] { return seed_input(run); });
  const auto parts = fuzz::split_parts(fuzz::as_text(data, size), 2);
  const fs::path dir = fuzz::fresh_scratch_dir() / "out";
  fuzz::write_file(dir.string() + ".partial/manifest.json", parts[0]);
  fuzz::write_file(dir.string() + ".partial/results.jsonl", parts[1]);
  for (const char* e : {"episode_0000", "episode_0001"})
    fs::create_directories(dir.string() + ".partial/" + e);
  fuzz::accept_or_refuse([&] {
    runs::RunFolder folder =
        runs::open_run_folder({dir.string(), false, true}, runs::run_kind(), run.configuration());
    if (folder.state() == runs::RunFolder::State::kResumed)
      (void)runs::keep_finished_episodes(folder.staging_dir(), {0, 1, 2, 3});
  });
  return 0;
}
