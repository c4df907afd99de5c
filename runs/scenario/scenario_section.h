// One section of a scenario file, read against the key table (runs/scenario/scenario_keys.h): each read
// names the key and its default, and takes the key's range or choices from the table, so the reader, the
// error messages, `vsgrasp config --keys` and docs/scenarios.md agree. A key read as another type than
// the table's, or missing from it, is a bug (std::logic_error).
#pragma once

#include <string>
#include <vector>

#include "runs/scenario/scenario_keys.h"
#include "runs/scenario/yaml_reader.h"

namespace vsgrasp::runs {

class ScenarioSection {
 public:
  explicit ScenarioSection(YamlMap map) : map_(std::move(map)) {}

  double number(const std::string& key, double fallback);
  int integer(const std::string& key, int fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string folder_name(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::string& fallback);
  Interval interval(const std::string& key, Interval fallback);
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback);
  std::vector<double> numbers_or_word(const std::string& key, const std::vector<double>& fallback);
  ScenarioSection section(const std::string& key) { return ScenarioSection(map_.map(key)); }
  bool has(const std::string& key) const { return map_.has(key); }
  void finish() const { map_.finish(); }
  const ResolvedTree& resolved() const { return map_.resolved(); }

 private:
  const ScenarioKey& entry(const std::string& key, KeyType type) const;

  YamlMap map_;
};

}  // namespace vsgrasp::runs
