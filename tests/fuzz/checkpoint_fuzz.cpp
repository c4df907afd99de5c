// A FIRL learner checkpoint (learning/checkpoint.h, the library's bit-exact learner state) loaded into the
// learner of the published scenario.
#include <fstream>
#include <iterator>

#include "common/assets_dir.h"
#include "learning/checkpoint.h"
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
  fuzz::write_seed_if_asked([] {
    const auto file = fuzz::fresh_scratch_dir() / "seed.checkpoint";
    learning::save_checkpoint(*learner, file.string());
    std::ifstream in(file);
    return std::string(std::istreambuf_iterator<char>(in), {});
  });
  const auto file = fuzz::fresh_scratch_dir() / "fuzz.checkpoint";
  fuzz::write_file(file, fuzz::as_text(data, size));
  fuzz::accept_or_refuse([&] { learning::load_checkpoint(*learner, file.string()); });
  return 0;
}
