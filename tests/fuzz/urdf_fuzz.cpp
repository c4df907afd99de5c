// A robot description as `vsgrasp run --urdf FILE` reads it: urdfdom's parse, the strict checks, and the
// simulated world built around it (the multibody, its joints and the scene), without rendering.
#include "sim/urdf_model.h"
#include "sim/world.h"
#include "tests/fuzz/fuzz_support.h"

using namespace vsgrasp;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::accept_or_refuse([&] {
    const sim::RobotModel model = sim::parse_urdf_string(std::string(fuzz::as_text(data, size)), "fuzz.urdf");
    sim::World world(sim::WorldConfig{}, model);
    world.step();
  });
  return 0;
}
