#include "learning/sigma_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace vsgrasp::learning {

SigmaSchedule::SigmaSchedule(const SigmaScheduleConfig& config) : config_(config) {
  if (!(config.leak > 0.0 && config.leak <= 1.0))
    throw std::invalid_argument("SigmaSchedule: leak must be in (0, 1], got " + std::to_string(config.leak));
  if (!(config.sigma_min >= 0.0 && config.sigma_min <= config.sigma_max)) {
    throw std::invalid_argument("SigmaSchedule: need 0 <= sigma_min <= sigma_max, got [" +
                                std::to_string(config.sigma_min) + ", " + std::to_string(config.sigma_max) +
                                "]");
  }
}

double SigmaSchedule::update(double r) {
  if (!std::isfinite(r))
    throw std::invalid_argument("SigmaSchedule::update: reinforcement must be finite, got " +
                                std::to_string(r));
  positive_sum_ = config_.leak * positive_sum_ + std::max(r, 0.0);
  negative_sum_ = config_.leak * negative_sum_ + std::max(-r, 0.0);
  double sigma = 1.0;                        // eq. (8), r = 0
  if (r > 0.0) sigma = 1.0 / positive_sum_;  // eq. (8), r > 0: 1/Σr
  if (r < 0.0) sigma = negative_sum_;        // eq. (8), r < 0: Σ|r|
  return std::clamp(sigma, config_.sigma_min, config_.sigma_max);
}

void SigmaSchedule::reset() { positive_sum_ = negative_sum_ = 0.0; }

void SigmaSchedule::set_sums(double positive_sum, double negative_sum) {
  positive_sum_ = positive_sum;
  negative_sum_ = negative_sum;
}

}  // namespace vsgrasp::learning
