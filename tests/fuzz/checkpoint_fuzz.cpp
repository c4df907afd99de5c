// A FIRL learner checkpoint (learning/checkpoint.h, the library's bit-exact learner state) loaded into the
// learner of the published scenario.
#include <fstream>
#include <iterator>

#include "learning/checkpoint.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/fuzz/paper_learner.h"

using namespace vsgrasp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  learning::FirlLearner& learner = fuzz::paper_srv_learner();
  fuzz::write_seed_if_asked([&] {
    const auto file = fuzz::fresh_scratch_dir() / "seed.checkpoint";
    learning::save_checkpoint(learner, file.string());
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), {});
  });
  const auto file = fuzz::fresh_scratch_dir() / "fuzz.checkpoint";
  fuzz::write_file(file, fuzz::as_text(data, size));
  fuzz::accept_or_refuse([&] { learning::load_checkpoint(learner, file.string()); });
  return 0;
}
