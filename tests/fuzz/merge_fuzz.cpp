// Two shard folders as `vsgrasp merge OUT SHARD0 SHARD1` reads them: each one's manifest.json and
// results.jsonl (parts 1–2 and 3–4 of the input; summary.json and the episode folders 0–3 are there), then
// the merged run folder written from them. The seed is shards 0/2 and 1/2 of a real 4-episode run.
#include "runs/study/merge_shards.h"
#include "tests/fuzz/fuzz_support.h"

using namespace vsgrasp;
namespace fs = std::filesystem;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto parts = fuzz::split_parts(fuzz::as_text(data, size), 4);
  const fs::path dir = fuzz::fresh_scratch_dir();
  std::vector<std::string> shards;
  for (int s = 0; s < 2; ++s) {
    const fs::path shard = dir / ("shard" + std::to_string(s));
    fuzz::write_file(shard / "manifest.json", parts[2 * s]);
    fuzz::write_file(shard / "results.jsonl", parts[2 * s + 1]);
    fuzz::write_file(shard / "summary.json", "{}\n");
    for (int e = 0; e < 4; ++e) fs::create_directories(shard / ("episode_000" + std::to_string(e)));
    shards.push_back(shard.string());
  }
  fuzz::accept_or_refuse([&] { runs::merge_shards((dir / "merged").string(), shards, false); });
  return 0;
}
