#include "runs/cli/config_command.h"

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "runs/cli/cli_checks.h"
#include "runs/controllers/arm_checks.h"
#include "runs/scenario/scenario_error.h"
#include "runs/scenario/scenario_key_reference.h"
#include "runs/scenario/scenario_overrides.h"
#include "runs/scenario/scenario_yaml.h"

namespace vsgrasp::runs {
namespace {

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw ScenarioError(path + ": cannot read the file");
  return text.str();
}

}  // namespace

void add_config_command(CLI::App& app) {
  struct Args {
    std::string file;
    std::vector<std::string> sets;
    std::string urdf;
    bool keys = false;
    bool keys_markdown = false;
    std::string doc;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("config", "print the resolved scenario (every key, defaults filled in)");
  CLI::Option* file =
      cmd->add_option("file", args->file,
                      "scenario YAML (default: the built-in set-up: paper motion, lit scene with shadows, "
                      "one-colour cube, model detector)")
          ->check(kInputFile);
  CLI::Option* set = cmd->add_option("--set", args->sets, "override a scenario key, KEY=VALUE (repeatable)");
  CLI::Option* urdf = cmd->add_option("--urdf", args->urdf,
                                      "check the scenario against this arm (default: assets/rvm2/rvm2.urdf)")
                          ->check(kInputFile);
  CLI::Option* keys = cmd->add_flag("--keys", args->keys,
                                    "list every scenario key, one a line: key, type, unit, default, allowed "
                                    "values, meaning");
  CLI::Option* markdown = cmd->add_flag(
      "--keys-markdown", args->keys_markdown,
      "print the key reference of docs/scenarios.md (markdown tables between their marker lines)");
  cmd->add_option("--doc", args->doc,
                  "with --keys-markdown: print this file with its generated key reference rewritten "
                  "(scripts/generate_scenario_docs.sh)")
      ->check(kInputFile)
      ->needs(markdown);
  for (CLI::Option* listing : {keys, markdown}) listing->excludes(file)->excludes(set)->excludes(urdf);
  keys->excludes(markdown);
  cmd->callback([args] {
    if (args->keys) {
      std::cout << scenario_keys_text();
      return;
    }
    if (args->keys_markdown) {
      std::cout << (args->doc.empty() ? scenario_keys_markdown()
                                      : with_generated_key_reference(read_text_file(args->doc), args->doc));
      return;
    }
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
