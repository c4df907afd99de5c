#include "runs/cli/record_command.h"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>

#include "runs/batch/shard.h"
#include "runs/cli/python_script.h"
#include "runs/cli/run_command.h"
#include "runs/controllers/controller_registry.h"
#include "runs/scenario/scenario_error.h"
#include "runs/study/run_batch.h"

namespace vsgrasp::runs {
namespace {

constexpr const char* kH5pyHint =
    "install the Debian packages python3, python3-numpy and python3-h5py (apt-get install python3-h5py)";

struct RecordArgs {
  RunRequest run;
  bool all = false;
};

}  // namespace

void add_record_command(CLI::App& app) {
  auto args = std::make_shared<RecordArgs>();
  CLI::App* cmd = app.add_subcommand(
      "record",
      "record demonstrations: run episodes of a controller that servoes through the grasp stage (ibvs, "
      "firl, a servo law) and write their servo frames and commands to DIR/demos.hdf5 (robomimic's layout)");
  std::string kinds = "controller (one that servoes through the grasp stage):";
  for (const auto& k : controller_kinds())
    if (k.servo_stage) kinds += "\n  " + k.name + ": " + k.description;
  cmd->add_option("--controller", args->run.options.controller, kinds)
      ->check(CLI::IsMember(controller_names()))
      ->capture_default_str();
  cmd->add_option("--set", args->run.sets, "override a scenario key, KEY=VALUE (repeatable)");
  cmd->add_option("--out", args->run.out_dir, "the folder: DIR/demos.hdf5 and the run folder DIR/run");
  cmd->add_option("--resume", args->run.resume_dir,
                  "the folder of an interrupted recording: finish its run, then write demos.hdf5");
  cmd->add_flag("--overwrite", args->run.overwrite, "replace an existing recording's run folder");
  add_run_flags(cmd, &args->run);
  cmd->add_flag("--all", args->all,
                "keep every episode with its outcome (default: the successful ones only)");
  cmd->callback([args] {
    RunRequest run = args->run;
    const std::string folder = !run.resume_dir.empty() ? run.resume_dir : run.out_dir;
    if (folder.empty()) throw ScenarioError("record: give the folder with --out DIR (or --resume DIR)");
    if (!run.resume_dir.empty() && !run.out_dir.empty() && run.resume_dir != run.out_dir)
      throw ScenarioError("record: --resume and --out name different folders; give one");
    const std::filesystem::path dir(folder);
    run.out_dir = (dir / "run").string();
    if (!run.resume_dir.empty()) run.resume_dir = run.out_dir;
    run.options.record_servo = true;
    if (run.shard.empty()) run.shard = to_string(shard_from_environment());
    if (parse_shard(run.shard).count > 1)
      throw ScenarioError("record: --shard is not supported; record with --jobs, or one record per seed");
    check_run_request(run, false);  // bad input: exit 2 before DIR is made
    std::filesystem::create_directories(dir);
    run_batch(run);
    std::vector<std::string> script_args{run.out_dir, (dir / "demos.hdf5").string()};
    if (args->all) script_args.push_back("--all");
    const int status = run_python_script("record/write_demos.py", script_args, kH5pyHint);
    if (status != 0) throw CLI::RuntimeError(status);  // the script has said why
  });
}

}  // namespace vsgrasp::runs
