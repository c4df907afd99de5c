#include "runs/bench/bench_controller.h"

#include <set>

#include "runs/controllers/controller_registry.h"
#include "runs/scenario/scenario_error.h"
#include "runs/study/run_request.h"

namespace vsgrasp::runs {
namespace {

std::vector<std::string> split_on(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

std::string folder_of(const std::string& label) {
  std::string out = label;
  for (char& c : out) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '.' || c == '_' || c == '+' || c == '-';
    if (!plain) c = '_';
  }
  return out;
}

void apply_option(BenchController& c, const std::string& option) {
  const std::size_t eq = option.find('=');
  const std::string key = option.substr(0, eq), value = eq == std::string::npos ? "" : option.substr(eq + 1);
  const auto refuse = [&](const std::string& what) {
    throw ScenarioError("--controllers " + c.label + ": option '" + option + "': " + what);
  };
  if (key == "freeze" && eq == std::string::npos) {
    c.options.freeze = true;
  } else if (key == "rule" && eq != std::string::npos) {
    c.options.rule = value;
  } else if (key == "weights" && eq != std::string::npos && !value.empty()) {
    c.options.weights = value;
  } else if (key == "predictor" && eq != std::string::npos) {
    c.options.predictor = value;
  } else if (eq != std::string::npos && key.find('.') != std::string::npos && !value.empty()) {
    c.sets.push_back(option);
  } else {
    refuse(
        "not an option (rule=paper|srv, weights=PATH, freeze, predictor=none|kalman, or a scenario "
        "override KEY=VALUE such as controller.variant=plain)");
  }
}

}  // namespace

BenchController parse_bench_controller(const std::string& text) {
  BenchController c;
  c.label = text;
  c.folder = folder_of(text);
  const std::vector<std::string> parts = split_on(text, ':');
  if (parts.front().empty())
    throw ScenarioError("--controllers '" + text + "': a controller's name comes first (NAME[:OPTION]...)");
  controller_kind(parts.front());  // an unknown name lists the available ones
  c.options.controller = parts.front();
  for (std::size_t i = 1; i < parts.size(); ++i) apply_option(c, parts[i]);
  if (c.folder == "." || c.folder == ".." || c.folder.size() > 100)
    throw ScenarioError("--controllers '" + text + "': names no usable folder (1-100 characters)");
  return c;
}

BenchController recorded_bench_controller(const std::string& label) {
  BenchController c;
  c.label = label;
  c.folder = folder_of(label);
  return c;
}

std::vector<BenchController> parse_bench_controllers(const std::vector<std::string>& texts) {
  std::vector<BenchController> out;
  std::set<std::string> folders;
  for (const auto& text : texts)
    for (const auto& item : split_on(text, ',')) {
      out.push_back(parse_bench_controller(item));
      if (!folders.insert(out.back().folder).second)
        throw ScenarioError("--controllers " + item + ": given twice (or its folder name '" +
                            out.back().folder + "' is another's)");
    }
  if (out.empty()) throw ScenarioError("--controllers: name at least one controller");
  return out;
}

}  // namespace vsgrasp::runs
