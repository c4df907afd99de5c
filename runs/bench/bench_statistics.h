// The statistics of a bench (docs/bench.md), on per-episode successes grouped by cell: the interquartile
// mean, the stratified bootstrap (episodes resampled within each cell), the paired bootstrap of two
// controllers on the same episodes, the exact McNemar test, and the performance profile.
#pragma once
#include <cstdint>
#include <vector>

namespace vsgrasp::runs {

/// One controller's outcomes: cells[c][e] is true when episode e of cell c was grasped.
using CellOutcomes = std::vector<std::vector<bool>>;

struct Estimate {
  double mean = 0, low = 0, high = 0;  // the point estimate and its 95 % percentile interval
};

/// The success rate of each cell (0 for a cell without episodes).
std::vector<double> cell_rates(const CellOutcomes& cells);

/// The mean of the middle half: the values sorted, floor(n / 4) dropped at each end (scipy's
/// trim_mean(x, 0.25), the IQM of Agarwal et al. 2021 over cells). Throws for an empty list.
double interquartile_mean(std::vector<double> values);

/// The linear-interpolation quantile (numpy's default) of a sorted, non-empty sample.
double sorted_quantile(const std::vector<double>& sorted, double q);

/// The mean success over cells and the IQM over cells, each with a 95 % stratified bootstrap interval:
/// `resamples` times, every cell's episodes are redrawn with replacement (seeded mt19937_64; the index is
/// floor(u n) with u the top 53 bits of a word over 2^53), and the statistic recomputed.
struct Scores {
  Estimate mean, iqm;
};
Scores bootstrap_scores(const CellOutcomes& cells, int resamples, std::uint64_t seed);

/// The difference a − b of the mean success over cells on the same episodes, with a 95 % paired bootstrap
/// interval (one set of redrawn episode indices per resample, used for both), and the probability of
/// improvement: per cell the chance that a random episode is grasped by a and not b, with ties counted
/// half, averaged over cells (on paired binary outcomes this is 0.5 + difference / 2, with its interval
/// from the same resamples). The two must have the same cells and episode counts.
struct PairedComparison {
  Estimate difference, probability_of_improvement;
};
PairedComparison paired_bootstrap(const CellOutcomes& a, const CellOutcomes& b, int resamples,
                                  std::uint64_t seed);

/// Two-sided exact McNemar test on the discordant episodes: min(1, 2 P[X <= min(n_a, n_b)]) with
/// X ~ Binomial(n_a + n_b, 1/2); 1 when there is no discordant episode.
double mcnemar_exact_p(int a_only, int b_only);

/// The fraction of cells whose success rate is at least each tau.
std::vector<double> performance_profile(const std::vector<double>& rates, const std::vector<double>& taus);

}  // namespace vsgrasp::runs
