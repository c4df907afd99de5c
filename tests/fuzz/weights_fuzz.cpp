// A FIRL weights file as `vsgrasp run --controller firl --weights FILE` reads it (initial_firl_weights):
// loaded, put into the srv learner of the published scenario (the shape check) and checked against the
// scenario's adapter settings. The learner is built once: its critic is not the input.
#include "common/assets_dir.h"
#include "learning/weights_file.h"
#include "runs/controllers/firl_settings.h"
#include "runs/scenario/scenario.h"
#include "tests/fuzz/fuzz_support.h"

using namespace vsgrasp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const runs::Scenario paper = runs::load_scenario(assets_dir() + "/scenarios/paper.yaml");
  static const auto learner = [] {
    runs::RunOptions options;
    options.controller = "firl";
    options.rule = "srv";
    return runs::make_firl_learner(paper, options, 1);
  }();
  const auto file = fuzz::fresh_scratch_dir() / "fuzz.weights";
  fuzz::write_file(file, fuzz::as_text(data, size));
  fuzz::accept_or_refuse([&] {
    const learning::FirlWeights w = learning::load_weights(file.string());
    learning::apply_weights(w, *learner, file.string());
    runs::check_firl_weights_fit(w, paper, file.string());
  });
  return 0;
}
