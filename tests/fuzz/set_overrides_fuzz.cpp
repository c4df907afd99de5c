// `--set KEY=VALUE` lists as `vsgrasp run --scenario paper.yaml --set ...` reads them: one override per input
// line, applied to the published scenario, then loaded, checked against the arm and drawn as a run does.
#include "common/assets_dir.h"
#include "runs/controllers/arm_checks.h"
#include "runs/scenario/episode_setup.h"
#include "runs/scenario/scenario_overrides.h"
#include "runs/scenario/seeding.h"
#include "tests/fuzz/fuzz_support.h"

using namespace vsgrasp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string paper = assets_dir() + "/scenarios/paper.yaml";
  std::string_view text = fuzz::as_text(data, size);
  fuzz::accept_or_refuse([&] {
    std::vector<runs::ScenarioOverride> overrides;
    while (!text.empty()) {
      const std::size_t end = std::min(text.find('\n'), text.size());
      overrides.push_back(runs::parse_override(std::string(text.substr(0, end))));
      text.remove_prefix(std::min(end + 1, text.size()));
    }
    const runs::Scenario s = runs::load_checked_scenario(paper, overrides, "", false);
    for (std::uint64_t e = 0; e < 3; ++e) (void)runs::draw_episode_setup(s, runs::episode_seed(1, e));
  });
  return 0;
}
