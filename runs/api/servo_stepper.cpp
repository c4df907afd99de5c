#include "runs/api/servo_stepper.h"

#include "runs/batch/episode_pool.h"
#include "runs/controllers/ibvs_episode_controller.h"
#include "sim/render/renderer.h"

namespace vsgrasp::runs {
namespace {

/// Thrown on the thread where it waits for an action and gets a new start or the end instead: unwinds the
/// episode (a RunInterrupted, which the episode loop lets through).
class Abandoned : public RunInterrupted {
 public:
  Abandoned() : RunInterrupted("the episode was abandoned") {}
};

}  // namespace

// the caller's speeds as the servo law's command
class ServoStepper::StepLaw : public control::ServoLaw {
 public:
  explicit StepLaw(ServoStepper& stepper) : stepper_(stepper) {}
  control::ServoCommand command(const control::IbvsOutput& ibvs, double t_s) override {
    control::ServoCommand c;
    c.qdot_radps = stepper_.await_action(ibvs, t_s);
    return c;
  }
  void pause(double) override {}

 private:
  ServoStepper& stepper_;
};

// ibvs's grasp stage with the caller in place of the image-Jacobian step
class ServoStepper::StepController : public IbvsEpisodeController {
 public:
  StepController(const ControllerContext& c, ServoStepper& stepper)
      : IbvsEpisodeController(c.scenario, c.options, c.arm, c.intrinsics), law_(stepper) {
    set_servo_law(&law_);
  }

 private:
  StepLaw law_;
};

ServoStepper::ServoStepper(const Scenario& scenario, const RunOptions& options, const std::string& urdf_path)
    : scenario_(scenario), options_(options), urdf_path_(urdf_path) {
  thread_ = std::thread([this] { run(); });
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return thread_waits_ || error_; });
  if (error_) {
    lock.unlock();
    thread_.join();
    std::rethrow_exception(error_);
  }
}

ServoStepper::~ServoStepper() {
  {
    std::lock_guard lock(mutex_);
    request_ = Request::kQuit;
  }
  changed_.notify_all();
  thread_.join();
}

std::optional<EpisodeResult> ServoStepper::start(int episode, std::uint64_t seed) {
  {
    std::lock_guard lock(mutex_);
    next_episode_ = episode;
    next_seed_ = seed;
  }
  return exchange(Request::kStart);
}

std::optional<EpisodeResult> ServoStepper::step(const control::Vector5d& qdot_radps) {
  {
    std::lock_guard lock(mutex_);
    action_ = qdot_radps;
  }
  return exchange(Request::kAction);
}

std::optional<EpisodeResult> ServoStepper::exchange(Request request) {
  std::unique_lock lock(mutex_);
  request_ = request;
  thread_waits_ = false;
  changed_.notify_all();
  changed_.wait(lock, [this] { return thread_waits_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  return result_;
}

control::Vector5d ServoStepper::await_action(const control::IbvsOutput& ibvs, double t_s) {
  std::unique_lock lock(mutex_);
  servo_input_ = ibvs;
  servo_time_s_ = t_s;
  result_.reset();
  thread_waits_ = true;
  changed_.notify_all();
  changed_.wait(lock, [this] { return request_ != Request::kNone; });
  if (request_ != Request::kAction) throw Abandoned();  // the request stays for run()
  request_ = Request::kNone;
  return action_;
}

void ServoStepper::run() {
  try {
    renderer_ = quiet_renderer();
  } catch (...) {
    std::lock_guard lock(mutex_);
    error_ = std::current_exception();
    changed_.notify_all();
    return;
  }
  std::unique_lock lock(mutex_);
  thread_waits_ = true;
  changed_.notify_all();
  for (;;) {
    changed_.wait(lock, [this] { return request_ != Request::kNone; });
    const Request request = std::exchange(request_, Request::kNone);
    if (request == Request::kQuit) break;
    if (request != Request::kStart) {  // an action without a servo frame waiting: nothing to do
      thread_waits_ = true;
      changed_.notify_all();
      continue;
    }
    const int episode = next_episode_;
    const std::uint64_t seed = next_seed_;
    lock.unlock();
    run_episode(episode, seed);
    lock.lock();
  }
  lock.unlock();
  renderer_.reset();
}

void ServoStepper::run_episode(int episode, std::uint64_t seed) {
  try {
    EpisodeResources resources;
    resources.renderer = renderer_.get();
    resources.urdf_path = urdf_path_;
    resources.controller_override = [this](const ControllerContext& c) {
      return std::make_unique<StepController>(c, *this);
    };
    episode_ = std::make_shared<Episode>(scenario_, options_, resources, episode, seed, "");
    std::optional<EpisodeResult> r = episode_->start();
    while (!r) r = episode_->advance();
    std::lock_guard lock(mutex_);
    result_ = std::move(r);
    thread_waits_ = true;
    changed_.notify_all();
  } catch (const Abandoned&) {
    // a new start or the end was asked for while a servo frame waited: run() takes the request
  } catch (...) {
    std::lock_guard lock(mutex_);
    error_ = std::current_exception();
    thread_waits_ = true;
    changed_.notify_all();
  }
}

}  // namespace vsgrasp::runs
