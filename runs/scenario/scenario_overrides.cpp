#include "runs/scenario/scenario_overrides.h"

#include <vector>

#include "runs/scenario/scenario_error.h"
#include "runs/scenario/yaml_documents.h"

namespace vsgrasp::runs {
namespace {

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (begin <= key.size()) {
    const std::size_t dot = std::min(key.find('.', begin), key.size());
    parts.push_back(key.substr(begin, dot - begin));
    begin = dot + 1;
  }
  return parts;
}

}  // namespace

ScenarioOverride parse_override(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw ScenarioError("--set '" + text +
                        "': expected KEY=VALUE with a dotted scenario key, e.g. --set motion.speed_mps=0.02");
  }
  return {text.substr(0, eq), text.substr(eq + 1)};
}

void apply_override(YAML::Node& tree, const ScenarioOverride& o) {
  const auto parts = split_key(o.key);
  for (const auto& p : parts) {
    if (p.empty()) throw ScenarioError("--set " + o.key + "=" + o.value + ": empty part in the key");
  }
  YAML::Node value;
  try {
    const std::vector<YAML::Node> docs = load_yaml_documents(o.value);
    if (docs.size() > 1)
      throw ScenarioError("--set " + o.key + "=" + o.value + ": the value holds " +
                          std::to_string(docs.size()) + " YAML documents; give one value");
    if (!docs.empty()) value = docs.front();
  } catch (const YAML::Exception& e) {
    throw ScenarioError("--set " + o.key + "=" + o.value + ": the value is not valid YAML: " + e.msg);
  }
  // "~", "null", "..." or blanks read as YAML null, which a scenario takes as "use the default": a --set
  // that silently sets nothing
  if (!value.IsDefined() || value.IsNull())
    throw ScenarioError("--set " + o.key + "=" + o.value +
                        ": the value is empty or YAML null; give a value (to keep the default, leave the "
                        "--set out)");
  YAML::Node at;
  at.reset(tree);
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    walked += (walked.empty() ? "" : ".") + parts[i];
    YAML::Node next = at[parts[i]];  // binds, does not assign (yaml-cpp: rebind only with reset)
    if (!next.IsDefined() || next.IsNull()) {
      at[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(at[parts[i]]);
    } else if (!next.IsMap()) {
      throw ScenarioError("--set " + o.key + "=" + o.value + ": '" + walked +
                          "' is a value, not a section; set it whole (e.g. --set " + walked + "=...)");
    }
    at.reset(next);
  }
  at[parts.back()] = value;
}

}  // namespace vsgrasp::runs
