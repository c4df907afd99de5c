#include "runs/controllers/controller_registry.h"

#include <algorithm>
#include <stdexcept>

#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace {

std::vector<ControllerKind> checked_kinds() {
  std::vector<ControllerKind> kinds = all_controller_kinds();
  std::stable_sort(kinds.begin(), kinds.end(), [](const ControllerKind& a, const ControllerKind& b) {
    return a.listing_order < b.listing_order;
  });
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    const ControllerKind& k = kinds[i];
    if (k.name.empty()) throw std::logic_error("controller registry: a kind without a name");
    if (static_cast<bool>(k.make) == static_cast<bool>(k.make_ground_truth))
      throw std::logic_error("controller kind " + k.name + ": set exactly one of make and make_ground_truth");
    for (std::size_t j = 0; j < i; ++j)
      if (kinds[j].name == k.name) throw std::logic_error("controller kind " + k.name + " is defined twice");
  }
  return kinds;
}

}  // namespace

const std::vector<ControllerKind>& controller_kinds() {
  static const std::vector<ControllerKind> kinds = checked_kinds();
  return kinds;
}

std::vector<std::string> controller_names() {
  std::vector<std::string> names;
  for (const auto& k : controller_kinds()) names.push_back(k.name);
  return names;
}

const ControllerKind* find_controller_kind(const std::string& name) {
  for (const auto& k : controller_kinds())
    if (k.name == name) return &k;
  return nullptr;
}

const ControllerKind& controller_kind(const std::string& name) {
  if (const ControllerKind* k = find_controller_kind(name)) return *k;
  std::string list;
  for (const auto& n : controller_names()) list += (list.empty() ? "" : ", ") + n;
  throw ScenarioError("--controller " + name + ": not available (available: " + list + ")");
}

std::string kinds_taking_learner_flags() {
  std::string list;
  for (const auto& k : controller_kinds())
    if (k.takes_learner_flags) list += (list.empty() ? "" : " or ") + k.name;
  return list;
}

void check_learner_flags(const ControllerKind& kind, const RunOptions& options) {
  const bool given = !options.weights.empty() || options.freeze || !options.rule.empty();
  if (given && !kind.takes_learner_flags)
    throw ScenarioError("--weights, --freeze and --rule apply to --controller " +
                        kinds_taking_learner_flags() + " only (got --controller " + kind.name + ")");
}

}  // namespace vsgrasp::runs
