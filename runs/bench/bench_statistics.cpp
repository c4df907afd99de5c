#include "runs/bench/bench_statistics.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace vsgrasp::runs {
namespace {

/// floor(u n), u in [0, 1) from the top 53 bits of one word: the same indices on every platform.
std::size_t draw_index(std::mt19937_64& rng, std::size_t n) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
  return std::min(n - 1, static_cast<std::size_t>(u * static_cast<double>(n)));
}

Estimate estimate(double point, std::vector<double> resampled) {
  std::sort(resampled.begin(), resampled.end());
  if (resampled.empty()) return {point, point, point};
  return {point, sorted_quantile(resampled, 0.025), sorted_quantile(resampled, 0.975)};
}

double mean_of(const std::vector<double>& v) {
  double sum = 0;
  for (const double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

/// One resample: each cell's episode indices redrawn with replacement.
std::vector<std::vector<std::size_t>> redraw(const CellOutcomes& cells, std::mt19937_64& rng) {
  std::vector<std::vector<std::size_t>> picks(cells.size());
  for (std::size_t c = 0; c < cells.size(); ++c) {
    picks[c].resize(cells[c].size());
    for (auto& i : picks[c]) i = draw_index(rng, cells[c].size());
  }
  return picks;
}

std::vector<double> rates_at(const CellOutcomes& cells, const std::vector<std::vector<std::size_t>>& picks) {
  std::vector<double> rates(cells.size(), 0.0);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    int k = 0;
    for (const std::size_t i : picks[c]) k += cells[c][i];
    if (!picks[c].empty()) rates[c] = static_cast<double>(k) / static_cast<double>(picks[c].size());
  }
  return rates;
}

}  // namespace

std::vector<double> cell_rates(const CellOutcomes& cells) {
  std::vector<double> rates;
  for (const auto& cell : cells) {
    int k = 0;
    for (const bool s : cell) k += s;
    rates.push_back(cell.empty() ? 0.0 : static_cast<double>(k) / static_cast<double>(cell.size()));
  }
  return rates;
}

double interquartile_mean(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("interquartile_mean of no values");
  std::sort(values.begin(), values.end());
  const std::size_t cut = values.size() / 4;
  const std::vector<double> middle(values.begin() + static_cast<long>(cut),
                                   values.end() - static_cast<long>(cut));
  return mean_of(middle);
}

double sorted_quantile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (at - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

Scores bootstrap_scores(const CellOutcomes& cells, int resamples, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> means, iqms;
  for (int r = 0; r < resamples; ++r) {
    const std::vector<double> rates = rates_at(cells, redraw(cells, rng));
    means.push_back(mean_of(rates));
    iqms.push_back(interquartile_mean(rates));
  }
  const std::vector<double> rates = cell_rates(cells);
  return {estimate(mean_of(rates), means), estimate(interquartile_mean(rates), iqms)};
}

PairedComparison paired_bootstrap(const CellOutcomes& a, const CellOutcomes& b, int resamples,
                                  std::uint64_t seed) {
  if (a.size() != b.size()) throw std::invalid_argument("paired_bootstrap: different cells");
  for (std::size_t c = 0; c < a.size(); ++c)
    if (a[c].size() != b[c].size()) throw std::invalid_argument("paired_bootstrap: different episodes");
  std::mt19937_64 rng(seed);
  std::vector<double> differences, improvements;
  for (int r = 0; r < resamples; ++r) {
    const auto picks = redraw(a, rng);
    const double d = mean_of(rates_at(a, picks)) - mean_of(rates_at(b, picks));
    differences.push_back(d);
    improvements.push_back(0.5 + d / 2);
  }
  const double d = mean_of(cell_rates(a)) - mean_of(cell_rates(b));
  return {estimate(d, differences), estimate(0.5 + d / 2, improvements)};
}

double mcnemar_exact_p(int a_only, int b_only) {
  const int n = a_only + b_only, k = std::min(a_only, b_only);
  if (n == 0) return 1.0;
  // P[X <= k] for X ~ Binomial(n, 1/2), each term exp(log C(n, i) - n log 2)
  double tail = 0;
  for (int i = 0; i <= k; ++i)
    tail +=
        std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
  return std::min(1.0, 2.0 * tail);
}

std::vector<double> performance_profile(const std::vector<double>& rates, const std::vector<double>& taus) {
  std::vector<double> fractions;
  for (const double tau : taus) {
    int at_least = 0;
    for (const double r : rates) at_least += r >= tau - 1e-12;
    fractions.push_back(rates.empty() ? 0.0
                                      : static_cast<double>(at_least) / static_cast<double>(rates.size()));
  }
  return fractions;
}

}  // namespace vsgrasp::runs
