#include "runs/cli/train_command.h"

#include <memory>

#include "runs/cli/cli_checks.h"
#include "runs/study/training.h"

namespace vsgrasp::runs {

void add_train_command(CLI::App& app) {
  auto args = std::make_shared<TrainRequest>();
  CLI::App* cmd = app.add_subcommand("train", "train the FIRL-DRNN learner over a batch of episodes");
  cmd->add_option("--scenario", args->scenario_file,
                  "scenario YAML (default: the built-in set-up: paper motion, lit scene with shadows, "
                  "one-colour cube, model detector)")
      ->check(kInputFile);
  cmd->add_option(
      "--set", args->sets,
      "override a scenario key, KEY=VALUE (repeatable), e.g. --set controller.firl.learning_rate=5e-4");
  cmd->add_option("--rule", args->rule, "learning rule (default: the scenario's controller.firl.rule)")
      ->check(CLI::IsMember(learning_rule_choices()));
  cmd->add_option("--episodes", args->episodes, "episodes")
      ->check(CLI::Range(1, kMaxEpisodes))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "base seed (episode draws, initial weights, exploration noise)")
      ->check(kSeed)
      ->capture_default_str();
  cmd->add_option("--out", args->out_dir, "output folder (default out/train_<rule>)")->check(kNonEmpty);
  cmd->add_option("--init", args->init_weights, "start from this weights file instead of a fresh net")
      ->check(kInputFile);
  cmd->add_flag(
      "--resume", args->resume,
      "continue the unfinished training in OUT.partial (starts it when there is none; a finished OUT: "
      "nothing to do)");
  cmd->add_flag("--overwrite", args->overwrite, "replace an existing output folder");
  cmd->add_option("--eval-every", args->eval_every,
                  "evaluate the net, frozen, on the held-out episodes before the first episode, after every "
                  "K episodes and at the end (held_out.csv, learning_curve.png); 0: never (default: a "
                  "tenth of --episodes, none for fewer than 20)")
      ->check(CLI::Range(0, kMaxEpisodes));
  cmd->add_option("--eval-episodes", args->eval_episodes, "held-out episodes per evaluation")
      ->check(CLI::Range(1, kMaxHeldOutEpisodes))
      ->capture_default_str();
  cmd->add_option("--eval-seed", args->eval_seed,
                  "base seed of the held-out episodes (never trained on; must differ from --seed)")
      ->check(kSeed)
      ->capture_default_str();
  cmd->callback([args] { train(*args); });
}

}  // namespace vsgrasp::runs
