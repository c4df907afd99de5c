#include "runs/cli/config_command.h"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "runs/cli/cli_checks.h"
#include "runs/controllers/arm_checks.h"
#include "runs/scenario/scenario_overrides.h"
#include "runs/scenario/scenario_yaml.h"

namespace vsgrasp::runs {

void add_config_command(CLI::App& app) {
  struct Args {
    std::string file;
    std::vector<std::string> sets;
    std::string urdf;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("config", "print the resolved scenario (every key, defaults filled in)");
  cmd->add_option("file", args->file,
                  "scenario YAML (default: the built-in set-up: paper motion, lit scene with shadows, "
                  "one-colour cube, model detector)")
      ->check(kInputFile);
  cmd->add_option("--set", args->sets, "override a scenario key, KEY=VALUE (repeatable)");
  cmd->add_option("--urdf", args->urdf,
                  "check the scenario against this arm (default: assets/rvm2/rvm2.urdf)")
      ->check(kInputFile);
  cmd->callback([args] {
    std::vector<ScenarioOverride> overrides;
    for (const auto& s : args->sets) overrides.push_back(parse_override(s));
    // what run refuses, config refuses
    const Scenario scenario = load_checked_scenario(args->file, overrides, args->urdf, true);
    const TopDownReach reach =
        top_down_reach(scenario, args->urdf.empty() ? control::ArmKinematics::rvm2()
                                                    : control::ArmKinematics::from_urdf_file(args->urdf));
    std::cout << "# resolved scenario of " << (args->file.empty() ? "the built-in defaults" : args->file)
              << ", hash " << scenario_hash(scenario) << "\n"
              << "# the arm's top-down reach at these grasp heights: " << reach.min_m << "-" << reach.max_m
              << " m from the J1 axis (workspace.reach_radius_m must lie inside)\n"
              << scenario_yaml(scenario);
  });
}

}  // namespace vsgrasp::runs
