// Scenario YAML as `vsgrasp run --scenario FILE` reads it: loaded, validated and checked against the arm,
// its warnings, its resolved text (`vsgrasp config`) and the draws of its first episodes.
#include "runs/controllers/arm_checks.h"
#include "runs/scenario/episode_setup.h"
#include "runs/scenario/scenario_warnings.h"
#include "runs/scenario/scenario_yaml.h"
#include "runs/scenario/seeding.h"
#include "tests/fuzz/fuzz_support.h"

using namespace vsgrasp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz::fresh_scratch_dir() / "scenario.yaml";
  fuzz::write_file(file, fuzz::as_text(data, size));
  fuzz::accept_or_refuse([&] {
    const runs::Scenario s = runs::load_checked_scenario(file.string(), {}, "", false);
    (void)runs::scenario_warnings(s);
    (void)runs::scenario_yaml(s);
    for (std::uint64_t e = 0; e < 3; ++e) (void)runs::draw_episode_setup(s, runs::episode_seed(1, e));
  });
  return 0;
}
