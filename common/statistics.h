// Summary statistics of samples, one home for the run summaries, the learning curve, the controllers'
// per-episode metrics, perception's robust estimates and the benchmarks. The medians differ on purpose:
// each caller's definition is part of its output format, so each has its own name.
#pragma once

#include <vector>

namespace vsgrasp {

/// Wilson score interval of a binomial proportion (z = 1.96: 95 %); [0, 1] for n = 0.
struct WilsonInterval {
  double low = 0, high = 1;
};
WilsonInterval wilson_interval(int successes, int n, double z = 1.959963984540054);

/// Quartiles by linear interpolation between order statistics (numpy's default, "linear"); the sample must
/// not be empty.
struct Quartiles {
  double q1 = 0, median = 0, q3 = 0;
};
Quartiles quartiles(std::vector<double> sample);

/// The median as 0.5 · (a + b) of the middle two for an even count (the middle value for an odd one).
/// Throws std::invalid_argument for an empty sample.
double median_of_middle_two(std::vector<double> sample);

/// The upper median: the value at index n / 2 of the sorted sample (the middle one for an odd count, the
/// upper of the middle two for an even count); reorders `sample`. Throws std::invalid_argument when empty.
double upper_median(std::vector<double>& sample);

}  // namespace vsgrasp
