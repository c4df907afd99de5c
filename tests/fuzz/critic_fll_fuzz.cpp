// The fuzzy critic's FLL file as `controller.firl.critic` names it: parsed by fuzzylite, checked, and
// evaluated over its inputs' ranges as the learner evaluates it.
#include "learning/fuzzy_critic.h"
#include "tests/fuzz/fuzz_support.h"

using namespace vsgrasp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::accept_or_refuse([&] {
    learning::FuzzyCritic critic =
        learning::FuzzyCritic::from_string(std::string(fuzz::as_text(data, size)), "fuzz.fll");
    const auto inputs = critic.inputs();
    for (double f : {0.0, 0.37, 1.0}) {
      std::vector<double> x;
      for (const auto& v : inputs) x.push_back(v.minimum + f * (v.maximum - v.minimum));
      (void)critic.evaluate(x);
    }
  });
  return 0;
}
