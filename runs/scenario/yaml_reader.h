// Strict reading of a YAML mapping: every value is type- and range-checked, unknown keys are errors.
// Messages name the file, the dotted key path, the line, the allowed range and the value found.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {

/// "[lo, hi]" as the reader's messages write a range.
std::string range_text(double lo, double hi);

/// A closed interval [min, max] drawn from per episode; a scalar in the file means min = max.
struct Interval {
  double min = 0, max = 0;
};

/// Every key read, with the value used (from the file or the default), in reading order: the resolved
/// scenario. Nested sections are nested objects; intervals are {min, max}.
using ResolvedTree = nlohmann::ordered_json;

/// One mapping node of a scenario file. Reads keys with defaults; `finish()` rejects keys never read.
/// Each read also records the value it returns in the resolved tree shared by the maps of one file.
class YamlMap {
 public:
  /// `node` may be undefined/null (an absent section): every read then yields its default.
  YamlMap(YAML::Node node, std::string key_path, std::shared_ptr<const std::string> file,
          std::shared_ptr<ResolvedTree> resolved = nullptr);

  /// Loads a whole file; throws ScenarioError if it is missing or is not a YAML mapping.
  static YamlMap load_file(const std::string& path);
  /// Reads a parsed root mapping; `label` names it in messages (a file name, "built-in scenario", ...).
  static YamlMap from_root(YAML::Node root, const std::string& label);
  /// Parses a file into its root node (not yet read); throws ScenarioError like load_file.
  static YAML::Node parse_file(const std::string& path);

  double number(const std::string& key, double fallback, double lo, double hi);
  int integer(const std::string& key, int fallback, int lo, int hi);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  /// A text that can be one folder name: 1-100 of letters, digits and . _ + - (not "." or "..").
  std::string folder_name(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  /// `{min: a, max: b}` or a scalar; both ends within [lo, hi] and min <= max.
  Interval interval(const std::string& key, Interval fallback, double lo, double hi);
  /// A fixed-length list of numbers, each within [lo, hi].
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback, double lo,
                              double hi);
  /// Either the word `word` (returned as an empty list) or a list of `size` numbers within [lo, hi];
  /// `fallback` is empty (the word) or such a list.
  std::vector<double> numbers_or_word(const std::string& key, const std::vector<double>& fallback,
                                      std::size_t size, const std::string& word, double lo, double hi);
  YamlMap map(const std::string& key);
  /// A list of texts ([] when absent).
  std::vector<std::string> texts(const std::string& key);
  /// A list of mappings ([] when absent), each named `key[i]` in messages.
  std::vector<YamlMap> maps(const std::string& key);
  /// Throws ScenarioError at `key` (its line when it is in the file): "FILE:LINE: key 'K': what".
  [[noreturn]] void refuse(const std::string& key, const std::string& what) const;
  bool has(const std::string& key) const;

  /// Throws ScenarioError naming the first key that was never read, with the allowed keys.
  void finish() const;

  const std::string& file() const { return *file_; }
  /// The dotted path of `key` in this map (motion.speed_mps).
  std::string full_key(const std::string& key) const;
  /// The values read so far from this file (every map of it).
  const ResolvedTree& resolved() const { return *resolved_; }

 private:
  [[noreturn]] void fail(const std::string& key, const YAML::Node& at, const std::string& what) const;
  YAML::Node get(const std::string& key);
  double parse_number(const std::string& key, const YAML::Node& value, double lo, double hi) const;
  void record(const std::string& key, ResolvedTree value);
  ResolvedTree& resolved_section();

  YAML::Node node_;
  std::string key_path_;
  std::shared_ptr<const std::string> file_;
  std::set<std::string> read_;
  std::shared_ptr<ResolvedTree> resolved_;
};

}  // namespace vsgrasp::runs
