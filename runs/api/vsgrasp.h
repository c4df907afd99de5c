// vsgrasp's public interface: what a program that links the installed library (find_package(vsgrasp),
// target vsgrasp::vsgrasp) uses to put its own controller on the shipped arm, camera, perception and judge
// (docs/api.md).
//
//   controllers   register_servo_law / register_controller / register_action_controller
//                 (runs/api/user_controllers.h), then run_batch(RunRequest) for one batch from code, or
//                 run_cli(argc, argv) (runs/cli/cli_main.h, a header of its own) for the whole command line
//                 with `--controller NAME`
//   batches       RunRequest, run_batch, check_run_request (runs/study/run_batch.h), merge_shards
//                 (runs/study/merge_shards.h), TrainRequest and train (runs/study/training.h)
//   benches       runs::BenchRequest, runs::run_bench (runs/bench/run_bench.h), runs::merge_bench (shards,
//                 or benches of different controllers joined: runs/bench/merge_bench.h)
//   interfaces    control::ServoLaw and control::IbvsOutput (control/servo_law.h), EpisodeController and
//                 ControlCommand (runs/controllers/episode_controller.h), control::ControllerInput
//   stepping      Env: one camera frame per step, Gymnasium-style (runs/api/env.h)
//   versions      tool_version(), build_commit(), version_line() (common/build_info.h)
#pragma once

#include "common/build_info.h"
#include "control/controller_input.h"
#include "control/servo_law.h"
#include "runs/api/action_controller.h"
#include "runs/api/env.h"
#include "runs/api/user_controllers.h"
#include "runs/bench/merge_bench.h"
#include "runs/bench/run_bench.h"
#include "runs/controllers/episode_controller.h"
#include "runs/study/merge_shards.h"
#include "runs/study/run_batch.h"
#include "runs/study/training.h"

namespace vsgrasp {

using runs::Action;
using runs::BatchResult;
using runs::check_run_request;
using runs::ControlCommand;
using runs::ControllerContext;
using runs::ControllerError;
using runs::ControllerInfo;
using runs::Env;
using runs::EnvConfig;
using runs::EnvStep;
using runs::EpisodeController;
using runs::merge_shards;
using runs::register_action_controller;
using runs::register_controller;
using runs::register_servo_law;
using runs::run_batch;
using runs::RunRequest;
using runs::train;
using runs::TrainRequest;
using runs::TrainResult;

}  // namespace vsgrasp
