// The key table is the reader's: every key the built-in scenario resolves has an entry and every entry is
// read; a value outside an entry's range or choices is refused with that range or those choices; the
// enums' names are the choices; the generated doc blocks are rewritten and a broken block is refused.
#include "runs/scenario/scenario_keys.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "runs/scenario/scenario.h"
#include "runs/scenario/scenario_key_reference.h"

namespace vsgrasp::runs {
namespace {

void leaves(const ResolvedTree& tree, const std::string& prefix, std::set<std::string>& out) {
  for (const auto& [key, value] : tree.items()) {
    const std::string dotted = prefix.empty() ? key : prefix + "." + key;
    const bool interval = value.is_object() && value.size() == 2 && value.contains("min");
    if (value.is_object() && !interval)
      leaves(value, dotted, out);
    else
      out.insert(dotted);
  }
}

std::string error_of(const std::string& key, const std::string& value) {
  try {
    load_scenario("", {{key, value}});
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "--set " << key << "=" << value << " was accepted";
  return "";
}

std::string text_of(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

TEST(ScenarioKeys, EveryResolvedKeyHasAnEntryAndEveryEntryIsRead) {
  std::set<std::string> resolved;
  leaves(load_scenario("").resolved, "", resolved);
  std::set<std::string> table;
  for (const ScenarioKey& k : scenario_keys()) {
    EXPECT_TRUE(table.insert(k.key).second) << "twice in the table: " << k.key;
    EXPECT_FALSE(k.meaning.empty()) << k.key;
    if (!k.unset_default.empty()) {
      EXPECT_FALSE(resolved.count(k.key))
          << k.key << " is resolved, yet its default is '" << k.unset_default << "'";
      std::set<std::string> when_set;
      const std::string value = k.type == KeyType::kInteger ? text_of(k.lo) : text_of(k.hi);
      leaves(load_scenario("", {{k.key, value}}).resolved, "", when_set);
      EXPECT_TRUE(when_set.count(k.key)) << k.key << " is not read when set";
    } else {
      EXPECT_TRUE(resolved.count(k.key)) << "in the table but never read: " << k.key;
    }
  }
  for (const auto& key : resolved) EXPECT_TRUE(table.count(key)) << "read but not in the table: " << key;
  EXPECT_THROW(scenario_key("motion.no_such_key"), std::logic_error);
}

TEST(ScenarioKeys, TheReaderRefusesWhatTheTableDoesNotAllowNamingIt) {
  for (const ScenarioKey& k : scenario_keys()) {
    switch (k.type) {
      case KeyType::kNumber:
      case KeyType::kInteger:
      case KeyType::kInterval: {
        const std::string above = error_of(k.key, text_of(k.hi + std::abs(k.hi) + 1.0));
        EXPECT_NE(above.find("key '" + k.key + "'"), std::string::npos) << above;
        EXPECT_NE(above.find("allowed " + allowed_text(k)), std::string::npos) << above;
        const std::string below = error_of(k.key, text_of(k.lo - std::abs(k.lo) - 1.0));
        EXPECT_NE(below.find("allowed " + allowed_text(k)), std::string::npos) << below;
        break;
      }
      case KeyType::kNumbers:
      case KeyType::kNumbersOrWord: {
        std::string list = "[";
        for (std::size_t i = 0; i < k.count; ++i)
          list += (i ? ", " : "") + text_of(k.hi + std::abs(k.hi) + 1.0);
        const std::string e = error_of(k.key, list + "]");
        EXPECT_NE(e.find("key '" + k.key + "'"), std::string::npos) << e;
        EXPECT_NE(e.find("allowed " + range_text(k.lo, k.hi)), std::string::npos) << e;
        break;
      }
      case KeyType::kChoice: {
        const std::string e = error_of(k.key, "no_such_choice");
        EXPECT_NE(e.find("key '" + k.key + "': expected one of {" + allowed_text(k) + "}"), std::string::npos)
            << e;
        break;
      }
      case KeyType::kBoolean:
        EXPECT_NE(error_of(k.key, "maybe").find("expected true or false"), std::string::npos) << k.key;
        break;
      case KeyType::kName:
        EXPECT_NE(error_of(k.key, "..").find("key '" + k.key + "'"), std::string::npos) << k.key;
        break;
    }
  }
}

TEST(ScenarioKeys, EnumChoicesAreTheEnumsNames) {
  EXPECT_EQ(scenario_key("motion.type").choices, (std::vector<std::string>{"line", "accel", "circle"}));
  EXPECT_EQ(scenario_key("controller.variant").choices,
            (std::vector<std::string>{"plain", "kalman", "feedforward"}));
  EXPECT_EQ(scenario_key("controller.depth_mode").choices,
            (std::vector<std::string>{"plane", "apparent_size", "reference"}));
  EXPECT_EQ(scenario_key("controller.firl.rule").choices, (std::vector<std::string>{"paper", "srv"}));
  EXPECT_EQ(load_scenario("", {{"motion.type", "circle"}}).motion.type, MotionType::kCircle);
}

TEST(ScenarioKeys, GeneratedBlocksAreRewrittenAndTheRestKept) {
  const std::string begin =
      "<!-- generated from runs/scenario/scenario_keys.cpp by scripts/generate_scenario_docs.sh: keys firl "
      "(edit the table there, not here) -->";
  const std::string end = "<!-- end of generated keys -->";
  const std::string doc =
      "# Title\n\nprose before\n" + begin + "\n| stale | table |\n" + end + "\nprose after\n";
  const std::string out = with_generated_key_reference(doc, "doc.md");
  EXPECT_EQ(out.rfind("# Title\n\nprose before\n" + begin + "\n", 0), 0u) << out;
  EXPECT_EQ(out.find("| stale |"), std::string::npos) << out;
  EXPECT_NE(out.find("| `controller.firl.n_units` | int |  | 30 | [5, 200] |"), std::string::npos) << out;
  EXPECT_EQ(out.find("`controller.variant`"), std::string::npos) << "another group's key in the firl block";
  EXPECT_EQ(out.substr(out.size() - end.size() - 13), end + "\nprose after\n");
  EXPECT_EQ(with_generated_key_reference(out, "doc.md"), out);

  EXPECT_THROW(with_generated_key_reference("x\n" + begin + "\n| row |\n", "doc.md"), ScenarioError);
  std::string unknown = begin;
  unknown.replace(unknown.find("keys firl"), 9, "keys camera");
  EXPECT_THROW(with_generated_key_reference(unknown + "\n" + end + "\n", "doc.md"), ScenarioError);
}

}  // namespace
}  // namespace vsgrasp::runs
