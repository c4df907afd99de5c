// A FIRL weights file as `vsgrasp run --controller firl --weights FILE` reads it (initial_firl_weights):
// loaded, put into the srv learner of the published scenario (the shape check) and checked against the
// scenario's adapter settings. The learner is built once: its critic is not the input.
#include "learning/weights_file.h"
#include "runs/controllers/firl_settings.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/fuzz/paper_learner.h"

using namespace vsgrasp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = fuzz::fresh_scratch_dir() / "fuzz.weights";
  fuzz::write_file(file, fuzz::as_text(data, size));
  fuzz::accept_or_refuse([&] {
    const learning::FirlWeights w = learning::load_weights(file.string());
    learning::apply_weights(w, fuzz::paper_srv_learner(), file.string());
    runs::check_firl_weights_fit(w, fuzz::paper_scenario(), file.string());
  });
  return 0;
}
