// bench_rtrl: one 30-unit FIRL/RTRL step (N = 30 units, M = 8 inputs, K = 5 outputs, weighted inputs).
// Prints the median µs per step over many steps, a breakdown, and heap allocations per step (should be 0).
// The net and the step are rtrl_case.h's, which bench_all times against its floor.
// Run: build/tests/bench/bench_rtrl [steps]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "learning/drnn.h"
#include "learning/firl_learner.h"
#include "learning/fuzzy_critic.h"
#include "tests/bench/bench_timer.h"
#include "tests/bench/rtrl_case.h"

namespace {
std::atomic<long long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

using Clock = std::chrono::steady_clock;
using vsgrasp::learning::Drnn;
using vsgrasp::learning::DrnnConfig;
using vsgrasp::learning::FirlConfig;
using vsgrasp::learning::FirlLearner;
using vsgrasp::learning::FuzzyCritic;
using vsgrasp::learning::InputCoupling;
using vsgrasp::learning::LearningRule;

template <class F>
double median_us(int steps, F&& f) {
  std::vector<double> t(static_cast<std::size_t>(steps));
  for (int i = 0; i < steps; ++i) {
    const auto a = Clock::now();
    f(i);
    t[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::micro>(Clock::now() - a).count();
  }
  return vsgrasp::bench::median(t);
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 20000;
  std::printf("bench_rtrl: N=30 M=8 K=5, %d steps, median per step (Eigen %d.%d.%d)\n", steps,
              EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
  for (InputCoupling coupling : {InputCoupling::kWeighted, InputCoupling::kDirect}) {
    vsgrasp::bench::RtrlCase rtrl(coupling);
    Drnn& net = rtrl.net;
    std::mt19937_64& rng = rtrl.rng;
    const std::vector<Eigen::VectorXd>& xs = rtrl.xs;
    const DrnnConfig net_config = net.config();
    const double mults = 30.0 * 30.0 * net.n_weights();  // W_uu·Z

    // forward + sensitivities (eq. 7, 12)
    const double t_step = median_us(steps, [&](int i) { rtrl.step(i); });
    // update (eq. 10, 13) and applying it
    const double t_update = median_us(steps, [&](int) { rtrl.update(); });
    // forward alone (h = W v, tanh), for the breakdown
    Eigen::VectorXd v = Eigen::VectorXd::Zero(net.n_columns()), h(30), mu(30);
    const double t_forward = median_us(steps, [&](int i) {
      v.head(30) = net.y();
      if (coupling == InputCoupling::kWeighted) v.tail(8) = xs[i % 256];
      h.noalias() = net.weights() * v;
      mu.array() = h.array().tanh();
    });

    // the whole FIRL step (critic + update + σ + forward + RTRL), paper rule
    FirlConfig config;
    config.net = net_config;
    config.rule = LearningRule::kPaper;
    config.learning_rate = 1e-6;
    config.sigma_schedule = {1.0, 0.01, 1.0};
    FirlLearner learner(
        config, FuzzyCritic::from_file(std::string(VSGRASP_ASSETS_DIR) + "/critic/firl_critic.fll"), rng);
    learner.step(xs[0], 10.0, 0.0, rng);
    const double t_external =
        median_us(steps, [&](int i) { learner.step(xs[i % 256], 10.0, -0.3, rng, 0.2); });
    const long long alloc_before = g_allocations.load();
    const double t_firl =
        median_us(steps, [&](int i) { learner.step(xs[i % 256], 10.0 + (i % 7), -0.3, rng); });
    const double allocs_per_step = static_cast<double>(g_allocations.load() - alloc_before) / steps;
    const long long alloc_drnn = g_allocations.load();
    for (int i = 0; i < 1000; ++i) net.step(xs[i % 256], 0.1, rng);
    const double drnn_allocs = static_cast<double>(g_allocations.load() - alloc_drnn) / 1000;

    std::printf("\n[%s inputs] weights N*Q = %d, Z = 30 x %d, W_uu*Z = %.0f k multiply-adds\n",
                vsgrasp::learning::to_string(coupling), net.n_weights(), net.n_weights(), mults / 1000);
    std::printf("  forward + sensitivities (Drnn::step)        %8.1f us  (forward alone %.2f us)\n", t_step,
                t_forward);
    std::printf("  update eq. (13) + apply                     %8.1f us\n", t_update);
    std::printf(
        "  forward + sensitivities + update            %8.1f us  <- the figure to watch (target <= 500)\n",
        t_step + t_update);
    std::printf("  FirlLearner::step, external r (no critic)   %8.1f us\n", t_external);
    std::printf("  FirlLearner::step with fuzzy critic         %8.1f us  (critic ~ %.1f us)\n", t_firl,
                t_firl - t_external);
    std::printf("  GFLOP/s in Drnn::step (2 flops per mult-add) %7.2f\n", 2 * mults / (t_step * 1e3));
    std::printf("  heap allocations per step: Drnn::step %.2f, FirlLearner::step incl. fuzzylite %.2f\n",
                drnn_allocs, allocs_per_step);
  }
  return 0;
}
