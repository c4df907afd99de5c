#include "runs/scenario/scenario_yaml.h"

#include <yaml-cpp/yaml.h>

#include "common/provenance.h"

namespace vsgrasp::runs {
namespace {

void emit(YAML::Emitter& out, const ResolvedTree& value) {
  if (value.is_object()) {
    const bool small = value.size() <= 2 && value.contains("min");  // an interval reads best on one line
    if (small) out << YAML::Flow;
    out << YAML::BeginMap;
    for (const auto& [key, item] : value.items()) {
      out << YAML::Key << key << YAML::Value;
      emit(out, item);
    }
    out << YAML::EndMap;
  } else if (value.is_array()) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const auto& item : value) emit(out, item);
    out << YAML::EndSeq;
  } else if (value.is_string()) {
    out << YAML::DoubleQuoted << value.get<std::string>();
  } else {
    out << value.dump();  // numbers and booleans: nlohmann's shortest round-trip text
  }
}

}  // namespace

std::string scenario_yaml(const Scenario& scenario) {
  YAML::Emitter out;
  emit(out, scenario.resolved);
  return std::string(out.c_str()) + "\n";
}

std::string scenario_hash(const Scenario& scenario) { return text_hash(scenario_yaml(scenario)); }

}  // namespace vsgrasp::runs
