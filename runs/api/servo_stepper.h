// The stepping environment's servo action mode (docs/api.md, "Action modes"): the grasp stage of ibvs runs
// search, approach, descent, close and lift as in `vsgrasp run`, and on each frame on which it servoes it
// asks the caller for the servo law's five joint speeds, as a ServoLaw is asked. The episode runs on a
// thread of its own, which also creates and uses the EGL context: a step hands one action over and returns
// at the next servo frame or at the episode's end; both sides never run at once.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "control/ibvs_controller.h"
#include "runs/episode/episode_result.h"
#include "runs/episode/episode_runner.h"
#include "runs/scenario/run_options.h"
#include "runs/scenario/scenario.h"

namespace vsgrasp::runs {

class ServoStepper {
 public:
  /// Starts the episode thread and creates its renderer; throws render::EglError (from the thread) when no
  /// context can be made.
  ServoStepper(const Scenario& scenario, const RunOptions& options, const std::string& urdf_path);
  /// Abandons a running episode and ends the thread.
  ~ServoStepper();
  ServoStepper(const ServoStepper&) = delete;
  ServoStepper& operator=(const ServoStepper&) = delete;

  /// Abandons a running episode and starts episode `episode` with `seed`; returns at its first servo frame,
  /// or the result when it ended before one.
  std::optional<EpisodeResult> start(int episode, std::uint64_t seed);
  /// The joint speeds for the current servo frame; returns at the next servo frame, or the result.
  std::optional<EpisodeResult> step(const control::Vector5d& qdot_radps);

  /// Valid between a start()/step() that returned no result and the next call (the thread then waits):
  /// the servo frame's figures (what a ServoLaw's command() gets) and its time.
  const control::IbvsOutput& servo_input() const { return servo_input_; }
  double servo_time_s() const { return servo_time_s_; }
  /// The current episode (while the thread waits, after a start()); null before the first. A copy keeps
  /// its frame buffers alive after the next start().
  std::shared_ptr<const Episode> episode() const { return episode_; }

 private:
  enum class Request { kNone, kStart, kAction, kQuit };
  class StepLaw;
  class StepController;

  void run();  // the thread: its renderer, then episodes as requested
  void run_episode(int episode, std::uint64_t seed);
  /// Called on the thread by the stage's law: publishes the frame, waits for its action (or an abandon).
  control::Vector5d await_action(const control::IbvsOutput& ibvs, double t_s);
  /// Called on the caller's side: posts `request`, waits until the thread waits again.
  std::optional<EpisodeResult> exchange(Request request);

  Scenario scenario_;
  RunOptions options_;
  std::string urdf_path_;

  std::mutex mutex_;
  std::condition_variable changed_;
  Request request_ = Request::kNone;
  bool thread_waits_ = false;  // the thread waits for a request (after a servo frame or an episode's end)
  int next_episode_ = 0;
  std::uint64_t next_seed_ = 0;
  control::Vector5d action_ = control::Vector5d::Zero();
  std::optional<EpisodeResult> result_;
  std::exception_ptr error_;

  control::IbvsOutput servo_input_;
  double servo_time_s_ = 0;
  std::unique_ptr<render::Renderer> renderer_;  // made, used and freed on the thread
  std::shared_ptr<Episode> episode_;
  std::thread thread_;
};

}  // namespace vsgrasp::runs
