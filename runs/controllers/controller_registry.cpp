#include "runs/controllers/controller_registry.h"

#include <algorithm>
#include <deque>
#include <stdexcept>

#include "runs/scenario/scenario_error.h"

namespace vsgrasp::runs {
namespace {

void check_kind(const ControllerKind& k) {
  if (k.name.empty()) throw std::logic_error("controller registry: a kind without a name");
  if (static_cast<bool>(k.make) == static_cast<bool>(k.make_ground_truth))
    throw std::logic_error("controller kind " + k.name + ": set exactly one of make and make_ground_truth");
}

std::deque<ControllerKind> checked_kinds() {
  std::vector<ControllerKind> kinds = all_controller_kinds();
  std::stable_sort(kinds.begin(), kinds.end(), [](const ControllerKind& a, const ControllerKind& b) {
    return a.listing_order < b.listing_order;
  });
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    const ControllerKind& k = kinds[i];
    check_kind(k);
    for (std::size_t j = 0; j < i; ++j)
      if (kinds[j].name == k.name) throw std::logic_error("controller kind " + k.name + " is defined twice");
  }
  return {kinds.begin(), kinds.end()};
}

// the build's kinds, then the ones a program registered (a deque: references stay valid as it grows)
std::deque<ControllerKind>& registry() {
  static std::deque<ControllerKind> kinds = checked_kinds();
  return kinds;
}

}  // namespace

const std::deque<ControllerKind>& controller_kinds() { return registry(); }

void register_controller_kind(ControllerKind kind) {
  check_kind(kind);
  const bool valid_name = std::all_of(kind.name.begin(), kind.name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
  });
  if (!valid_name || kind.name.front() == '-')
    throw ScenarioError("controller name '" + kind.name +
                        "': use lower-case letters, digits, '_', '-' and '.' (it names --controller and the "
                        "run's folders)");
  kind.user_supplied = true;
  for (auto& k : registry()) {
    if (k.name == kind.name && k.user_supplied) {  // a program's kind registered again: the new one
      kind.listing_order = k.listing_order;
      k = std::move(kind);
      return;
    }
  }
  if (find_controller_kind(kind.name))
    throw ScenarioError("controller name '" + kind.name + "' is a shipped controller's (shipped: " + [] {
      std::string list;
      for (const auto& n : controller_names()) list += (list.empty() ? "" : ", ") + n;
      return list;
    }() + "); choose another name");
  int last = 0;
  for (const auto& k : registry()) last = std::max(last, k.listing_order);
  kind.listing_order = last + 1;
  registry().push_back(std::move(kind));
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
