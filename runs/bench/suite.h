// A benchmark suite (docs/bench.md): a versioned list of cells, each a base scenario with overrides, in
// named splits (dev for tuning, test for reporting) that give each cell its episodes and seeds. Loading
// resolves and checks every cell's scenario, so a suite that loads is one every cell of which can run.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {

/// The format of suite files this build reads, and the judge's rules (raised when they change).
inline constexpr int kSuiteFormat = 1;
inline constexpr int kJudgeRevision = 1;

struct SuiteSplit {
  std::string name;
  std::uint64_t seed = 0;  // combined with each cell's name into the cell's base seed
  int episodes = 0;        // per cell, unless the cell sets its own
};

struct SuiteCell {
  std::string name, axis, description;
  std::string scenario;           // as the suite file writes it (relative to the suite's folder)
  std::string scenario_path;      // the file that is read
  std::vector<std::string> sets;  // KEY=VALUE overrides: the suite's `set`, then the cell's
  std::vector<std::pair<std::string, int>> episodes;  // per split, where the cell overrides the split
  Scenario resolved;
  std::string scenario_hash;
};

struct Suite {
  std::string file, name, description;
  int version = 0;
  std::vector<SuiteSplit> splits;
  std::vector<SuiteCell> cells;
  std::string urdf_hash;  // the arm every cell runs (the default URDF)
  std::string hash;       // of everything that decides an episode's outcome (suite_identity)
};

/// Reads and checks a suite file: unknown keys, a missing or repeated cell or split name, a scenario that
/// `vsgrasp config` would refuse. Throws ScenarioError naming the file, its line, the cell and the key.
Suite load_suite(const std::string& path);

/// What the suite hash covers: the format, name and version, the judge's revision, the arm, and per cell
/// its name, resolved scenario hash, and per split its episode count and base seed.
nlohmann::ordered_json suite_identity(const Suite& suite);

/// The split named `name`; throws ScenarioError naming the file and the splits there are.
const SuiteSplit& find_split(const Suite& suite, const std::string& name);

/// A cell's episodes in a split, and its base seed: split seed + FNV-1a 64 of the cell's name (so a cell
/// keeps its episodes when others are added, removed or reordered).
int cell_episodes(const SuiteCell& cell, const SuiteSplit& split);
std::uint64_t cell_seed(const SuiteCell& cell, const SuiteSplit& split);

}  // namespace vsgrasp::runs
