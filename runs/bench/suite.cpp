#include "runs/bench/suite.h"

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "common/assets_dir.h"
#include "common/provenance.h"
#include "runs/controllers/arm_checks.h"
#include "runs/scenario/scenario_overrides.h"
#include "runs/scenario/scenario_yaml.h"
#include "runs/scenario/yaml_documents.h"
#include "runs/scenario/yaml_reader.h"
#include "runs/study/run_request.h"

namespace vsgrasp::runs {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

YamlMap suite_root(const std::string& path) {
  const std::string problem = input_file_problem(path);
  if (!problem.empty())
    throw ScenarioError(path + ": " + problem + " (give a suite file, e.g. assets/suites/v1.yaml)");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw ScenarioError(path + ": cannot read the suite file");
  std::vector<YAML::Node> docs;
  try {
    docs = load_yaml_documents(text.str());
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (docs.size() != 1 || !docs.front().IsMap())
    throw ScenarioError(path + ": a suite file is one YAML mapping (name:, version:, splits:, cells:)");
  return YamlMap(docs.front(), "", std::make_shared<const std::string>(path), nullptr);
}

std::vector<SuiteSplit> read_splits(YamlMap& root) {
  if (!root.has("splits")) root.refuse("splits", "missing: name at least one split (dev:, test:)");
  YamlMap section = root.map("splits");
  std::vector<SuiteSplit> splits;
  for (const char* name : {"dev", "test"}) {
    YamlMap s = section.map(name);  // read even when absent: the message for another name lists both
    if (!section.has(name)) continue;
    SuiteSplit split{name, 0, 0};
    for (const char* key : {"seed", "episodes"})
      if (!s.has(key)) s.refuse(key, std::string("missing: the split's ") + key);
    split.seed = static_cast<std::uint64_t>(s.integer("seed", 0, 0, 2000000000));
    split.episodes = s.integer("episodes", 0, 1, kMaxEpisodes);
    s.finish();
    splits.push_back(split);
  }
  section.finish();  // a split of another name: "unknown key (allowed here: dev, test)"
  if (splits.empty()) root.refuse("splits", "holds no split: give dev: and/or test:");
  return splits;
}

SuiteCell read_cell(YamlMap& m, const std::string& suite_dir, const std::vector<SuiteSplit>& splits,
                    const std::vector<std::string>& suite_sets, std::set<std::string>& names) {
  SuiteCell cell;
  if (!m.has("name")) m.refuse("name", "missing: every cell has a name");
  cell.name = m.folder_name("name", "");
  if (!names.insert(cell.name).second)
    m.refuse("name", "cell '" + cell.name + "' appears twice: cell names are unique");
  cell.axis = m.text("axis", "base");
  cell.description = m.text("description", "");
  if (!m.has("scenario")) m.refuse("scenario", "missing: the cell's base scenario file");
  cell.scenario = m.text("scenario", "");
  cell.scenario_path = (fs::path(suite_dir) / cell.scenario).lexically_normal().string();
  cell.sets = suite_sets;  // the suite's own overrides first, then the cell's
  for (auto& s : m.texts("set")) cell.sets.push_back(std::move(s));
  YamlMap per_split = m.map("episodes");  // read even when absent: unknown-key messages list it
  for (const auto& split : splits)
    if (per_split.has(split.name))
      cell.episodes.emplace_back(split.name, per_split.integer(split.name, 0, 1, kMaxEpisodes));
  per_split.finish();
  m.finish();
  std::vector<ScenarioOverride> overrides;
  try {
    for (const auto& s : cell.sets) overrides.push_back(parse_override(s));
    cell.resolved = load_checked_scenario(cell.scenario_path, overrides, "", false);
  } catch (const ScenarioError& e) {
    throw ScenarioError(m.file() + ": cell '" + cell.name + "': " + e.what());
  }
  cell.scenario_hash = scenario_hash(cell.resolved);
  return cell;
}

}  // namespace

Suite load_suite(const std::string& path) {
  YamlMap root = suite_root(path);
  Suite suite;
  suite.file = path;
  const int format = root.integer("format", kSuiteFormat, 1, 1000);
  if (format != kSuiteFormat)
    root.refuse("format", "format " + std::to_string(format) + " is not one this build reads (" +
                              std::to_string(kSuiteFormat) + ")");
  if (!root.has("name")) root.refuse("name", "missing: the suite's name (e.g. vsgrasp-v1)");
  suite.name = root.folder_name("name", "");
  suite.version = root.integer("version", 1, 1, 1000000);
  suite.description = root.text("description", "");
  suite.splits = read_splits(root);
  const std::vector<std::string> suite_sets = root.texts("set");
  const std::string dir = fs::path(path).parent_path().string();
  std::set<std::string> names;
  for (YamlMap& m : root.maps("cells"))
    suite.cells.push_back(read_cell(m, dir, suite.splits, suite_sets, names));
  if (suite.cells.empty()) root.refuse("cells", "holds no cell: list at least one");
  root.finish();
  suite.urdf_hash = file_hash(assets_dir() + "/rvm2/rvm2.urdf");
  suite.hash = text_hash(suite_identity(suite).dump());
  return suite;
}

Json suite_identity(const Suite& suite) {
  Json j;
  j["format"] = kSuiteFormat;
  j["name"] = suite.name;
  j["version"] = suite.version;
  j["judge_revision"] = kJudgeRevision;
  j["urdf_hash"] = suite.urdf_hash;
  Json cells = Json::array();
  for (const auto& cell : suite.cells) {
    Json c;
    c["name"] = cell.name;
    c["scenario_hash"] = cell.scenario_hash;
    for (const auto& split : suite.splits)
      c[split.name] = {{"episodes", cell_episodes(cell, split)}, {"seed", cell_seed(cell, split)}};
    cells.push_back(c);
  }
  j["cells"] = cells;
  return j;
}

const SuiteSplit& find_split(const Suite& suite, const std::string& name) {
  std::string names;
  for (const auto& split : suite.splits) {
    if (split.name == name) return split;
    names += (names.empty() ? "" : ", ") + split.name;
  }
  throw ScenarioError(suite.file + ": no split '" + name + "' (this suite has: " + names + ")");
}

int cell_episodes(const SuiteCell& cell, const SuiteSplit& split) {
  for (const auto& [name, episodes] : cell.episodes)
    if (name == split.name) return episodes;
  return split.episodes;
}

std::uint64_t cell_seed(const SuiteCell& cell, const SuiteSplit& split) {
  return split.seed + std::stoull(text_hash(cell.name), nullptr, 16);
}

}  // namespace vsgrasp::runs
