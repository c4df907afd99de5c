// controller.firl.* to the learner's configuration: the keys whose default depends on the rule take the
// rule's own when unset (credit delay: srv 1, paper 5; update clip: srv 0.01, paper none), and a value
// the scenario sets wins for both rules.
#include <gtest/gtest.h>

#include <cmath>

#include "runs/controllers/firl_settings.h"
#include "runs/scenario/scenario.h"
#include "runs/scenario/scenario_overrides.h"

namespace vsgrasp::runs {
namespace {

learning::FirlConfig config_of(const std::string& rule, const std::vector<std::string>& sets = {}) {
  std::vector<ScenarioOverride> overrides;
  for (const auto& s : sets) overrides.push_back(parse_override(s));
  const Scenario scenario =
      load_scenario(std::string(VSGRASP_ASSETS_DIR) + "/scenarios/paper.yaml", overrides);
  RunOptions options;
  options.controller = "firl";
  options.rule = rule;
  return firl_config(scenario, options);
}

TEST(FirlSettings, CreditDelayAndUpdateClipDefaultToTheRulesOwn) {
  EXPECT_EQ(config_of("srv").credit_delay_steps, 1);
  EXPECT_EQ(config_of("paper").credit_delay_steps, 5);
  EXPECT_DOUBLE_EQ(config_of("srv").max_update_norm, 0.01);
  EXPECT_TRUE(std::isinf(config_of("paper").max_update_norm));
  for (const char* rule : {"srv", "paper"}) {
    const auto c =
        config_of(rule, {"controller.firl.credit_delay_steps=3", "controller.firl.max_update_norm=0.5"});
    EXPECT_EQ(c.credit_delay_steps, 3) << rule;
    EXPECT_DOUBLE_EQ(c.max_update_norm, 0.5) << rule;
  }
}

TEST(FirlSettings, ReinforcementScaleAndConstantSigmaReachTheLearnerForBothRules) {
  for (const char* rule : {"srv", "paper"}) {
    const auto c = config_of(rule, {"controller.firl.reinforcement_scale=0.3",
                                    "controller.firl.sigma_schedule=constant", "controller.firl.sigma=0.05"});
    EXPECT_DOUBLE_EQ(c.reinforcement_scale, 0.3) << rule;
    EXPECT_FALSE(c.sigma_from_eq8) << rule;
    EXPECT_DOUBLE_EQ(c.constant_sigma, 0.05) << rule;
  }
  EXPECT_TRUE(config_of("paper").sigma_from_eq8);
}

}  // namespace
}  // namespace vsgrasp::runs
