#include "runs/scenario/scenario_section.h"

#include <stdexcept>

namespace vsgrasp::runs {

const ScenarioKey& ScenarioSection::entry(const std::string& key, KeyType type) const {
  const ScenarioKey& k = scenario_key(map_.full_key(key));
  if (k.type != type)
    throw std::logic_error("scenario key '" + k.key +
                           "' is read as another type than its entry in "
                           "runs/scenario/scenario_keys.cpp (" +
                           type_text(k) + ")");
  return k;
}

double ScenarioSection::number(const std::string& key, double fallback) {
  const ScenarioKey& k = entry(key, KeyType::kNumber);
  return map_.number(key, fallback, k.lo, k.hi);
}

int ScenarioSection::integer(const std::string& key, int fallback) {
  const ScenarioKey& k = entry(key, KeyType::kInteger);
  return map_.integer(key, fallback, static_cast<int>(k.lo), static_cast<int>(k.hi));
}

bool ScenarioSection::boolean(const std::string& key, bool fallback) {
  entry(key, KeyType::kBoolean);
  return map_.boolean(key, fallback);
}

std::string ScenarioSection::folder_name(const std::string& key, const std::string& fallback) {
  entry(key, KeyType::kName);
  return map_.folder_name(key, fallback);
}

std::string ScenarioSection::choice(const std::string& key, const std::string& fallback) {
  return map_.choice(key, fallback, entry(key, KeyType::kChoice).choices);
}

Interval ScenarioSection::interval(const std::string& key, Interval fallback) {
  const ScenarioKey& k = entry(key, KeyType::kInterval);
  return map_.interval(key, fallback, k.lo, k.hi);
}

std::vector<double> ScenarioSection::numbers(const std::string& key, const std::vector<double>& fallback) {
  const ScenarioKey& k = entry(key, KeyType::kNumbers);
  if (fallback.size() != k.count)
    throw std::logic_error(
        "scenario key '" + k.key + "': its default has " + std::to_string(fallback.size()) +
        " numbers, its entry in runs/scenario/scenario_keys.cpp " + std::to_string(k.count));
  return map_.numbers(key, fallback, k.lo, k.hi);
}

std::vector<double> ScenarioSection::numbers_or_word(const std::string& key,
                                                     const std::vector<double>& fallback) {
  const ScenarioKey& k = entry(key, KeyType::kNumbersOrWord);
  return map_.numbers_or_word(key, fallback, k.count, k.word, k.lo, k.hi);
}

}  // namespace vsgrasp::runs
