#pragma once
/// \file
/// The exploration noise's standard deviation as a function of the reinforcement, paper eq. (8):
///   σ = 1 / Σr    if r > 0
///   σ = 1         if r = 0
///   σ = Σ|r|      if r < 0
/// The paper does not say what Σ sums over. Our reading (documented in docs/firl.md): Σr in the
/// r > 0 case is the accumulated *positive* reinforcement S⁺ = Σ_τ max(r_τ, 0), Σ|r| in the r < 0 case the
/// accumulated *negative* reinforcement's magnitude S⁻ = Σ_τ max(−r_τ, 0), both including the current r and
/// both summed since reset() (the FIRL learner resets them at each episode start). With this reading
/// both cases are always defined (S⁺ > 0 when r > 0, S⁻ > 0 when r < 0): a run of good steps shrinks the
/// noise, a run of bad steps grows it. An optional leak λ ∈ (0, 1] gives S ← λS + term (λ = 1: plain sum).
/// The result is clipped to [sigma_min, sigma_max]; the defaults (0, +inf) give eq. (8) verbatim.
#include <limits>

namespace vsgrasp::learning {

struct SigmaScheduleConfig {
  double leak = 1.0;  ///< λ ∈ (0, 1]
  double sigma_min = 0.0;
  double sigma_max = std::numeric_limits<double>::infinity();
};

class SigmaSchedule {
 public:
  /// Throws std::invalid_argument unless 0 < leak ≤ 1 and 0 ≤ sigma_min ≤ sigma_max.
  explicit SigmaSchedule(const SigmaScheduleConfig& config = {});

  /// Accumulates r into the sums and returns σ of eq. (8) for it. Throws std::invalid_argument for a
  /// non-finite r.
  double update(double r);
  /// Clears both sums.
  void reset();

  double positive_sum() const { return positive_sum_; }
  double negative_sum() const { return negative_sum_; }
  /// Restores the sums (checkpoints).
  void set_sums(double positive_sum, double negative_sum);
  const SigmaScheduleConfig& config() const { return config_; }

 private:
  SigmaScheduleConfig config_;
  double positive_sum_ = 0.0;
  double negative_sum_ = 0.0;
};

}  // namespace vsgrasp::learning
