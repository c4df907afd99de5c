// YAML::LoadAll without yaml-cpp 0.7's endless loop (Debian 12's version): on a text its parser cannot
// read past, e.g. one that starts with ',', LoadAll returns an empty document at the same place again and
// again, allocating until memory runs out (fixed upstream after 0.7). The documents are first walked with
// a parser that must move on with every document; only then are they loaded.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace vsgrasp::runs {

/// The documents of `text`, as YAML::LoadAll gives them. Throws YAML::ParserException (line and column in
/// its mark) for invalid YAML, also where the parser stops making progress.
std::vector<YAML::Node> load_yaml_documents(const std::string& text);

}  // namespace vsgrasp::runs
