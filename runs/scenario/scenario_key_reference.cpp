#include "runs/scenario/scenario_key_reference.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "common/assets_dir.h"
#include "runs/scenario/scenario.h"
#include "runs/scenario/scenario_keys.h"

namespace vsgrasp::runs {
namespace {

constexpr const char* kBeginMarker =
    "<!-- generated from runs/scenario/scenario_keys.cpp by "
    "scripts/generate_scenario_docs.sh: keys ";
constexpr const char* kMarkerTail = " (edit the table there, not here) -->";
constexpr const char* kEndMarker = "<!-- end of generated keys -->";

/// The generated groups of docs/scenarios.md: controller.firl.*, the other controller.*, the rest.
std::string group_of(const std::string& key) {
  if (key.rfind("controller.firl.", 0) == 0) return "firl";
  if (key.rfind("controller.", 0) == 0) return "controller";
  return "main";
}

std::string number_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::string value_text(const ResolvedTree& v) {
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return number_text(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) {
    std::string t = "[";
    for (std::size_t i = 0; i < v.size(); ++i) t += (i ? ", " : "") + value_text(v[i]);
    return t + "]";
  }
  if (v.is_object() && v.contains("min") && v.contains("max")) {
    const std::string lo = value_text(v["min"]), hi = value_text(v["max"]);
    return lo == hi ? lo : "{" + lo + ", " + hi + "}";
  }
  return v.dump();
}

/// The built-in scenario's value of a dotted key, or the key's unset_default.
std::string default_text(const ScenarioKey& k, const ResolvedTree& resolved) {
  const ResolvedTree* at = &resolved;
  std::size_t begin = 0;
  while (at && begin <= k.key.size()) {
    const std::size_t dot = std::min(k.key.find('.', begin), k.key.size());
    const std::string part = k.key.substr(begin, dot - begin);
    at = at->is_object() && at->contains(part) ? &(*at)[part] : nullptr;
    begin = dot + 1;
  }
  if (at) return value_text(*at);
  if (!k.unset_default.empty()) return k.unset_default;
  throw std::logic_error("scenario key '" + k.key +
                         "' has no default: the built-in scenario does not read it");
}

const ResolvedTree& builtin_resolved() {
  static const Scenario builtin = load_scenario("");
  return builtin.resolved;
}

std::string labelled_allowed(const ScenarioKey& k) {
  switch (k.type) {
    case KeyType::kNumber:
    case KeyType::kInteger:
    case KeyType::kInterval:
      return "range " + allowed_text(k);
    case KeyType::kChoice:
      return "one of " + allowed_text(k);
    default:
      return allowed_text(k);
  }
}

/// The dotted table keys a YAML mapping sets, into `out`.
void collect_keys(const YAML::Node& node, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& kv : node) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    const bool is_key = std::any_of(scenario_keys().begin(), scenario_keys().end(),
                                    [&key](const ScenarioKey& k) { return k.key == key; });
    if (is_key)
      out.push_back(key);
    else if (kv.second.IsMap())
      collect_keys(kv.second, key, out);
  }
}

struct ShippedScenarios {
  std::vector<std::string> names;                          // file stems, sorted
  std::map<std::string, std::vector<std::string>> set_by;  // key -> stems that set it
};

const ShippedScenarios& shipped_scenarios() {
  static const ShippedScenarios shipped = [] {
    ShippedScenarios s;
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(assets_dir() + "/scenarios"))
      if (e.path().extension() == ".yaml") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      const std::string stem = f.stem().string();
      s.names.push_back(stem);
      std::vector<std::string> keys;
      collect_keys(YAML::LoadFile(f.string()), "", keys);
      for (const auto& k : keys) s.set_by[k].push_back(stem);
    }
    return s;
  }();
  return shipped;
}

/// "all", "all but realistic", "accel, circle" or "".
std::string set_by_text(const std::string& key) {
  const ShippedScenarios& shipped = shipped_scenarios();
  const auto it = shipped.set_by.find(key);
  const std::vector<std::string> by = it == shipped.set_by.end() ? std::vector<std::string>{} : it->second;
  const auto join = [](const std::vector<std::string>& names) {
    std::string t;
    for (const auto& n : names) t += (t.empty() ? "" : ", ") + n;
    return t;
  };
  if (by.size() == shipped.names.size()) return "all";
  if (by.size() > shipped.names.size() / 2 + 1) {
    std::vector<std::string> others;
    for (const auto& n : shipped.names)
      if (std::find(by.begin(), by.end(), n) == by.end()) others.push_back(n);
    return "all but " + join(others);
  }
  return join(by);
}

std::string cell(std::string text) {  // a markdown table cell: '|' escaped
  for (std::size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2))
    text.replace(at, 1, "\\|");
  return text;
}

std::string group_markdown(const std::string& group) {
  std::ostringstream md;
  md << "| key | type | unit | default | allowed | meaning | set by (assets/scenarios) |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const ScenarioKey& k : scenario_keys()) {
    if (group_of(k.key) != group) continue;
    const std::string def = default_text(k, builtin_resolved());
    const bool word = k.type == KeyType::kChoice || k.type == KeyType::kName ||
                      (k.type == KeyType::kNumbersOrWord && def == k.word);
    std::string allowed = allowed_text(k);
    if (!k.constraint.empty()) allowed += "; " + k.constraint;
    std::string meaning = k.meaning;
    if (!k.note.empty()) meaning += "; " + k.note;
    md << "| `" << k.key << "` | " << type_text(k) << " | " << k.unit << " | "
       << (word ? "`" + def + "`" : def) << " | " << cell(allowed) << " | " << cell(meaning) << " | "
       << set_by_text(k.key) << " |\n";
  }
  return md.str();
}

const std::vector<std::string>& groups() {
  static const std::vector<std::string> g{"main", "controller", "firl"};
  return g;
}

std::string begin_marker(const std::string& group) { return kBeginMarker + group + kMarkerTail; }

}  // namespace

std::string scenario_keys_text() {
  std::vector<std::vector<std::string>> rows;
  for (const ScenarioKey& k : scenario_keys())
    rows.push_back({k.key, type_text(k), k.unit.empty() ? "-" : k.unit,
                    "default " + default_text(k, builtin_resolved()), labelled_allowed(k), k.meaning});
  std::vector<std::size_t> width(rows.front().size(), 0);
  for (const auto& r : rows)
    for (std::size_t c = 0; c + 1 < r.size(); ++c) width[c] = std::max(width[c], r[c].size());
  std::ostringstream out;
  for (const auto& r : rows) {
    for (std::size_t c = 0; c + 1 < r.size(); ++c)
      out << r[c] << std::string(width[c] - r[c].size() + 2, ' ');
    out << r.back() << "\n";
  }
  return out.str();
}

std::string scenario_keys_markdown() {
  std::string md;
  for (const auto& g : groups())
    md += begin_marker(g) + "\n\n" + group_markdown(g) + "\n" + kEndMarker + "\n";
  return md;
}

std::string with_generated_key_reference(const std::string& doc, const std::string& doc_name) {
  std::istringstream in(doc);
  std::string out, line;
  int line_no = 0;
  bool inside = false;
  int begin_line = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (inside) {
      if (line != kEndMarker) continue;
      inside = false;
    } else if (line.rfind(kBeginMarker, 0) == 0) {
      const auto g = std::find_if(groups().begin(), groups().end(),
                                  [&line](const std::string& group) { return line == begin_marker(group); });
      if (g == groups().end())
        throw ScenarioError(doc_name + ":" + std::to_string(line_no) +
                            ": a generated key block of an unknown group (known: main, controller, firl)");
      out += line + "\n\n" + group_markdown(*g) + "\n";
      inside = true;
      begin_line = line_no;
      continue;
    }
    out += line + "\n";
  }
  if (inside)
    throw ScenarioError(doc_name + ":" + std::to_string(begin_line) +
                        ": a generated key block without its end line '" + kEndMarker + "'");
  return out;
}

}  // namespace vsgrasp::runs
