#include "runs/batch/episode_pool.h"

#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <iostream>
#include <stdexcept>
#include <utility>

#include "common/atomic_file.h"
#include "common/fd_write.h"
#include "common/user_input_error.h"
#include "runs/batch/results_log.h"
#include "runs/batch/run_manifest.h"
#include "runs/report/episode_plot.h"
#include "runs/scenario/scenario_error.h"
#include "runs/scenario/seeding.h"

namespace vsgrasp::runs {
namespace {

using Json = nlohmann::ordered_json;

/// Reads into `buffer` until it holds a whole line; returns it (without '\n'), or false at EOF.
bool read_line(int fd, std::string& buffer, std::string& line) {
  for (;;) {
    const std::size_t nl = buffer.find('\n');
    if (nl != std::string::npos) {
      line = buffer.substr(0, nl);
      buffer.erase(0, nl + 1);
      return true;
    }
    char chunk[1 << 16];
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    buffer.append(chunk, static_cast<std::size_t>(n));
  }
}

/// A worker process: start, say hello, then run each episode index read from `in` until EOF.
[[noreturn]] void worker_main(const EpisodeJob& job, int in, int out) {
  int code = 0;
  try {
    EpisodeWorker worker(job);
    write_all(out, Json{{"hello", worker.gl_info()}}.dump() + "\n", "worker pipe");
    std::string buffer, line;
    while (read_line(in, buffer, line)) {
      const EpisodeReport r = worker.run(std::stoi(line));
      write_all(out, Json{{"episode", r.episode}, {"line", r.line}, {"timing", r.timing}}.dump() + "\n",
                "worker pipe");
    }
  } catch (const std::exception& e) {
    const bool user = dynamic_cast<const UserInputError*>(&e) != nullptr;
    code = user ? 2 : 1;
    try {
      write_all(out, Json{{"error", e.what()}, {"user_input", user}}.dump() + "\n", "worker pipe");
    } catch (...) {
    }
  }
  std::_Exit(code);  // no static destructors or stdio flushes of the parent's state
}

/// The parent's way of rethrowing a worker's error: bad input stays bad input (exit 2).
[[noreturn]] void rethrow(const Json& message, const std::string& context) {
  const std::string text = context + message.value("error", std::string("unknown error"));
  if (message.value("user_input", false)) throw ScenarioError(text);
  throw std::runtime_error(text);
}

}  // namespace

std::unique_ptr<render::Renderer> quiet_renderer() {
  render::RendererOptions options;
  options.log = [](const std::string&) {};
  return render::Renderer::create(options);
}

EpisodeWorker::EpisodeWorker(const EpisodeJob& job) : job_(job), renderer_(quiet_renderer()) {
  resources_.renderer = renderer_.get();
  resources_.urdf_path = job.urdf_path;
  if (job.controller_batch) resources_.controller_batch = *job.controller_batch;
}

EpisodeWorker::~EpisodeWorker() = default;

Json EpisodeWorker::gl_info() const { return manifest_gl(renderer_->info()); }

EpisodeReport EpisodeWorker::run(int episode) {
  const std::filesystem::path dir = job_.episode_dir(episode);
  EpisodeResult r = run_episode(*job_.scenario, *job_.options, resources_, episode,
                                episode_seed(job_.base_seed, static_cast<std::uint64_t>(episode)), dir);
  write_file_atomically(dir / "timing.json", r.timing.dump(2) + "\n");
  if (job_.options->write_trajectory) write_episode_plot(dir / "trajectory.csv", dir / "plot.png");
  sync_tree(dir);  // the episode's files are durable before its results line is written
  return {episode, to_json(r).dump(), r.timing};
}

ForkHooks& fork_hooks() {
  static ForkHooks hooks;
  return hooks;
}

void set_fork_hooks(ForkHooks hooks) { fork_hooks() = std::move(hooks); }

int usable_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1L, sysconf(_SC_NPROCESSORS_ONLN));
}

EpisodePool::EpisodePool(const EpisodeJob& job, int jobs) {
  if (jobs <= 1) {
    local_ = std::make_unique<EpisodeWorker>(job);
    gl_info_ = local_->gl_info();
    return;
  }
  start_children(job, jobs);
  jobs_ = static_cast<int>(children_.size());
}

EpisodePool::~EpisodePool() { stop(true); }

void EpisodePool::start_children(const EpisodeJob& job, int jobs) {
  if (!std::getenv("LP_NUM_THREADS")) {  // llvmpipe: share the cores between the workers
    const std::string threads = std::to_string(std::max(1, usable_cores() / jobs));
    ::setenv("LP_NUM_THREADS", threads.c_str(), 0);
  }
  ::signal(SIGPIPE, SIG_IGN);  // a dead worker shows as EPIPE / EOF, not as a killed parent
  const pid_t parent = ::getpid();
  for (int w = 0; w < jobs; ++w) fork_worker(job, parent);
  keep_started_workers();
}

void EpisodePool::fork_worker(const EpisodeJob& job, pid_t parent) {
  int down[2], up[2];
  if (::pipe(down) != 0 || ::pipe(up) != 0)
    throw std::runtime_error(std::string("cannot create worker pipes: ") + std::strerror(errno));
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const ForkHooks& hooks = fork_hooks();
  if (hooks.before) hooks.before();
  const pid_t pid = ::fork();
  if (pid != 0 && hooks.in_parent) hooks.in_parent();
  if (pid < 0) throw std::runtime_error(std::string("cannot fork a worker: ") + std::strerror(errno));
  if (pid == 0) {
    if (hooks.in_child) hooks.in_child();
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // a killed run takes its workers with it
    if (::getppid() != parent) std::_Exit(1);
    for (const Child& c : children_) {
      ::close(c.to_child);
      ::close(c.from_child);
    }
    ::close(down[1]);
    ::close(up[0]);
    worker_main(job, down[0], up[1]);
  }
  ::close(down[0]);
  ::close(up[1]);
  children_.push_back({pid, down[1], up[0], "", -1});
}

void EpisodePool::keep_started_workers() {
  // a worker that cannot start (its EGL context, say) leaves the run to the others: results do not
  // depend on the number of workers; bad input fails every worker alike and stops the run
  std::vector<Child> started;
  Json failure;
  for (Child& c : children_) {
    Json hello;
    const pid_t pid = c.pid;
    try {
      hello = receive(c);
    } catch (const std::runtime_error& e) {
      hello = {{"error", e.what()}};
    }
    if (!hello.contains("hello")) {
      if (hello.value("user_input", false)) rethrow(hello, "worker " + std::to_string(pid) + ": ");
      close_child(c);
      failure = hello;
      std::cerr << "vsgrasp: worker process " << pid
                << " could not start: " << hello.value("error", std::string("unknown error"))
                << "\nvsgrasp: the run goes on with the workers that started\n";
      continue;
    }
    if (gl_info_.is_null()) gl_info_ = hello["hello"];
    if (hello["hello"] != gl_info_) {
      throw std::runtime_error("the workers got different GL renderers (" + gl_info_.dump() + " vs " +
                               hello["hello"].dump() + "): results would depend on the worker; use --jobs 1");
    }
    started.push_back(c);
  }
  children_ = std::move(started);
  if (children_.empty()) rethrow(failure, "no worker process could start; the last one said: ");
}

void EpisodePool::close_child(Child& c) {
  if (c.to_child >= 0) ::close(c.to_child);
  if (c.from_child >= 0) ::close(c.from_child);
  c.to_child = c.from_child = -1;
  if (c.pid > 0) {
    int status = 0;
    ::waitpid(c.pid, &status, 0);
    c.pid = -1;
  }
}

Json EpisodePool::receive(Child& c) {
  std::string line;
  if (!read_line(c.from_child, c.buffer, line)) {
    int status = 0;
    ::waitpid(c.pid, &status, 0);
    const pid_t pid = c.pid;
    c.pid = -1;
    std::string how = "exited with status " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status)) {
      const char* name = ::sigabbrev_np(WTERMSIG(status));
      how = "was killed by signal " + std::to_string(WTERMSIG(status)) + " (SIG" + (name ? name : "?") +
            ": " + ::strsignal(WTERMSIG(status)) + ")";
    }
    throw std::runtime_error("worker process " + std::to_string(pid) + " " + how +
                             (c.busy_with >= 0 ? " during episode " + std::to_string(c.busy_with) : ""));
  }
  return Json::parse(line);
}

void EpisodePool::run(const std::vector<int>& episodes,
                      const std::function<void(const EpisodeReport&)>& on_done) {
  if (local_) {
    for (const int e : episodes) on_done(local_->run(e));
    return;
  }
  std::deque<int> queue(episodes.begin(), episodes.end());
  const auto give_work = [&](Child& c) {
    if (queue.empty()) return;
    c.busy_with = queue.front();
    queue.pop_front();
    write_all(c.to_child, std::to_string(c.busy_with) + "\n", "worker pipe");
  };
  for (Child& c : children_) give_work(c);
  for (;;) {
    std::vector<pollfd> fds;
    std::vector<Child*> who;
    for (Child& c : children_) {
      if (c.busy_with < 0) continue;
      fds.push_back({c.from_child, POLLIN, 0});
      who.push_back(&c);
    }
    if (fds.empty()) break;
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) {
        if (fork_hooks().on_signal) fork_hooks().on_signal();
        continue;
      }
      throw std::runtime_error(std::string("poll: ") + std::strerror(errno));
    }
    for (std::size_t k = 0; k < fds.size(); ++k) {
      if (!fds[k].revents) continue;
      Child& c = *who[k];
      const Json m = receive(c);
      if (!m.contains("line")) rethrow(m, "episode " + std::to_string(c.busy_with) + ": ");
      c.busy_with = -1;
      on_done({m["episode"].get<int>(), m["line"].get<std::string>(), m["timing"]});
      give_work(c);
    }
  }
  stop(false);
}

void EpisodePool::stop(bool kill_them) {
  for (Child& c : children_) {
    if (c.to_child >= 0) ::close(c.to_child);  // EOF: an idle worker exits
    c.to_child = -1;
  }
  for (Child& c : children_) {
    if (kill_them && c.pid > 0) ::kill(c.pid, SIGKILL);
    close_child(c);
  }
  children_.clear();
}

}  // namespace vsgrasp::runs
