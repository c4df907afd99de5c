#include "runs/cli/run_command.h"

#include <memory>

#include "runs/batch/shard.h"
#include "runs/cli/cli_checks.h"
#include "runs/controllers/controller_registry.h"
#include "runs/study/run_batch.h"

namespace vsgrasp::runs {

void add_run_flags(CLI::App* cmd, RunRequest* args) {
  cmd->add_option("--predictor", args->options.predictor, "target predictor for closed-loop controllers")
      ->check(CLI::IsMember(predictor_choices()))
      ->capture_default_str();
  cmd->add_option("--scenario", args->scenario_file,
                  "scenario YAML (default: the built-in set-up: paper motion, lit scene with shadows, "
                  "one-colour cube, model detector)")
      ->check(kInputFile);
  cmd->add_option("--episodes", args->episodes, "number of episodes of the whole run (all shards)")
      ->check(CLI::Range(1, kMaxEpisodes))
      ->capture_default_str();
  cmd->add_option(
         "--first-episode", args->first_episode,
         "index of the first episode (split a run over processes: results depend only on seed and index)")
      ->check(CLI::Range(0, kMaxFirstEpisode))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "base seed; episode seeds derive from (seed, index)")
      ->check(kSeed)
      ->capture_default_str();
  cmd->add_option("--jobs", args->jobs, "worker processes, each with its own EGL context (0: one per core)")
      ->check(CLI::Range(0, kMaxJobs))
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "no progress lines (warnings, errors and the final line only)");
  cmd->add_option("--urdf", args->urdf_path, "robot description (default assets/rvm2/rvm2.urdf)")
      ->check(kInputFile);
  cmd->add_option("--speed-mps", args->speed_mps, "override the cube speed (--set motion.speed_mps=X), m/s")
      ->check(kFiniteNumber & CLI::Range(0.0, kMaxSpeedMps));
  cmd->add_option("--frames", args->options.frames_every, "export every K-th camera frame as PNG (0: none)")
      ->check(CLI::Range(0, kMaxFramesEvery));
  cmd->add_flag("--video", args->options.video,
                "write episode_NNNN/eye.mp4 and overview.mp4: every camera frame with the overlays of "
                "--frames, H.264 at the camera rate (needs the ffmpeg program)");
  cmd->add_flag("--log-steps", args->options.log_steps, "log every physics step in trajectory.csv");
  cmd->add_flag("--fig7", args->options.fig7,
                "write episode_NNNN/fig7.png: first and last servoing frame (the paper's Fig. 7)");
  cmd->add_option("--rule", args->options.rule, "firl: learning rule (default: controller.firl.rule)")
      ->check(CLI::IsMember(learning_rule_choices()));
  cmd->add_option("--weights", args->options.weights,
                  "firl: weights file every episode starts from (default assets/firl/<rule>.weights; "
                  "'untrained': a fresh random net)")
      ->check(kWeightsFile);
  cmd->add_flag("--freeze", args->options.freeze, "firl: no weight updates and no exploration noise");
}

void add_run_options(CLI::App* cmd, RunRequest* args) {
  std::string kinds = "controller:";
  for (const auto& k : controller_kinds()) kinds += "\n  " + k.name + ": " + k.description;
  cmd->add_option("--controller", args->options.controller, kinds)
      ->check(CLI::IsMember(controller_names()))
      ->capture_default_str();
  cmd->add_option("--set", args->sets,
                  "override a scenario key, KEY=VALUE (repeatable), e.g. --set motion.speed_mps=0.02");
  cmd->add_option("--out", args->out_dir, "output folder (default out/<scenario name>)")->check(kNonEmpty);
  cmd->add_option("--resume", args->resume_dir,
                  "output folder of an interrupted run of the same command: redo only its unfinished "
                  "episodes (starts the run if the folder does not exist)")
      ->check(kNonEmpty);
  cmd->add_option(
      "--shard", args->shard,
      "i/N: run every N-th episode starting at the i-th (default: SLURM_ARRAY_TASK_ID minus "
      "SLURM_ARRAY_TASK_MIN / SLURM_ARRAY_TASK_COUNT, else 0/1); combine the shards with `vsgrasp merge`");
  cmd->add_flag("--overwrite", args->overwrite, "replace an existing output folder (or an interrupted run)");
  add_run_flags(cmd, args);
}

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunRequest>();
  CLI::App* cmd = app.add_subcommand("run", "run a batch of grasping episodes");
  add_run_options(cmd, args.get());
  cmd->callback([args] {
    RunRequest request = *args;
    if (request.shard.empty()) request.shard = to_string(shard_from_environment());
    run_batch(request);
  });
}

}  // namespace vsgrasp::runs
