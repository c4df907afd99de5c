// Clocks and the median the benchmarks report: wall time (steady clock) for anything that may run on
// other threads (llvmpipe rasterises on its own), thread CPU time for single-threaded work on a shared
// machine, and the median of N repetitions of one measurement.
#pragma once

#include <time.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <vector>

namespace vsgrasp::bench {

/// Which clock a measurement reads.
enum class TimeSource { kWall, kThreadCpu };

/// Microseconds on the given clock (an arbitrary origin; only differences mean anything).
inline double now_us(TimeSource source = TimeSource::kWall) {
  if (source == TimeSource::kThreadCpu) {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
  }
  using Clock = std::chrono::steady_clock;
  return std::chrono::duration<double, std::micro>(Clock::now().time_since_epoch()).count();
}

/// Median of `values` (the mean of the middle two for an even count). Throws on an empty vector.
inline double median(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("bench::median: no values");
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  if (values.size() % 2 == 1) return values[mid];
  const double below = *std::max_element(values.begin(), values.begin() + mid);
  return 0.5 * (below + values[mid]);
}

/// Microseconds per call of f() over `calls` calls in a row (one repetition of a block measurement).
template <class F>
double us_per_call(int calls, F&& f, TimeSource source = TimeSource::kWall) {
  const double t0 = now_us(source);
  for (int i = 0; i < calls; ++i) f(i);
  return (now_us(source) - t0) / calls;
}

}  // namespace vsgrasp::bench
