// `vsgrasp merge OUT BENCH...` (docs/bench.md): one bench folder from several, of two kinds.
// - The shards of one bench (`--shard i/N`): the same suite, split, controllers and cap, shards 0..N-1
//   each once; the run folders are merged episode by episode.
// - Finished benches of one suite, split and cap with different controllers (joined): their run folders
//   are brought together unchanged and bench.json is computed over all the controllers, with the pairs
//   between them, so a controller is compared with published ones without re-running those.
// Controllers are known by their labels only, so benches of Python or plug-in controllers merge too.
#pragma once
#include <string>
#include <vector>

namespace vsgrasp::runs {

/// Writes OUT (through OUT.partial, so nothing half-written is left). Throws ScenarioError naming the
/// folder and the key that differs, a controller in two benches, or an unfinished bench.
void merge_bench(const std::string& out, const std::vector<std::string>& dirs, bool overwrite);

}  // namespace vsgrasp::runs
