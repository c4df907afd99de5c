#pragma once
/// \file
/// Fuzzy-inference-based reinforcement learning (FIRL) of the DRNN, paper §3.2 (Fig. 2), eq. (8)–(13).
///
/// One learning step takes numbers only (no simulator types):
///   (network input x(t), image error e(t) of eq. 14, its change Δe(t), optional external reinforcement)
///     → critic: r(t) = FuzzyCritic(e, Δe)   (an external reinforcement, when given, replaces it)
///     → weight update crediting the action that *caused* Δe, i.e. the outputs emitted by the previous
///       step, with that step's sensitivities z (no update on the first step of an episode)
///     → divergence check (non-finite or |w| above the limit → LearnerStatus::kDiverged)
///     → σ(t) (eq. 8 for the paper rule) → forward step eq. (7)+(12) with noise Λ(σ) → new outputs.
///
/// Learning rules:
///  - LearningRule::kPaper — eq. (13) exactly: Δw_pq = η · r · Σ_k E_k · z^k_pq with E_k = |1 − r| · y_k
///    (eq. 10), y_k the unit's whole emitted output including the noise Λ; σ from eq. (8).
///  - LearningRule::kSrv — stochastic real-valued units (Gullapalli 1990), a REINFORCE-style rule:
///    Δw_pq = η · (r − r̄) · Σ_k (y_k − μ_k)/σ · z^k_pq, r̄ ← r̄ + β(r − r̄) after each update; σ is
///    constant or eq. (8). It correlates the reinforcement with the noise actually added.
/// Both can clip the update's Frobenius norm (‖ΔW‖ ≤ max_update_norm; off by default for kPaper).
#include <Eigen/Dense>

#include <deque>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include "common/enum_names.h"
#include "learning/drnn.h"
#include "learning/fuzzy_critic.h"
#include "learning/sigma_schedule.h"

namespace vsgrasp::learning {

enum class LearningRule { kPaper, kSrv };
inline constexpr EnumNames<LearningRule, 2> kLearningRuleNames{
    "learning rule", {{{LearningRule::kPaper, "paper"}, {LearningRule::kSrv, "srv"}}}};
const char* to_string(LearningRule rule);
/// "paper" or "srv"; throws std::invalid_argument otherwise.
LearningRule learning_rule_from_string(const std::string& s);

/// Expected outcome of a step (misuse is an exception).
enum class LearnerStatus { kOk, kDiverged };
inline constexpr EnumNames<LearnerStatus, 2> kLearnerStatusNames{
    "learner status", {{{LearnerStatus::kOk, "ok"}, {LearnerStatus::kDiverged, "diverged"}}}};

/// Thrown by FirlLearner::step when called after the learner diverged.
class LearnerDivergedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct FirlConfig {
  DrnnConfig net;
  LearningRule rule = LearningRule::kPaper;
  double learning_rate = 1e-3;         ///< η
  SigmaScheduleConfig sigma_schedule;  ///< eq. (8); defaults = verbatim
  bool sigma_from_eq8 = true;          ///< false → constant_sigma
  double constant_sigma = 0.15;        ///< with sigma_from_eq8 = false
  bool noise_on_outputs_only = false;  ///< Λ on the K output units only (SRV recipe) instead of all N
  double baseline_rate = 0.05;         ///< β of the kSrv baseline r̄
  double max_update_norm = std::numeric_limits<double>::infinity();  ///< clip of ‖ΔW‖_F
  double max_abs_weight = 100.0;                                     ///< |w| above this → kDiverged
  double initial_weight_stddev = 0.1;                                ///< W ~ N(0, s²) at construction
  bool zero_output_rows = false;                                     ///< output units' weights start at 0
  bool frozen = false;  ///< no weight updates and no exploration noise (σ = 0): the net's mean action
  /// r(t) = clamp(scale · critic(e, Δe), −1, 1); an external reinforcement is used as given
  double reinforcement_scale = 1.0;
  /// r(t) credits the action emitted `credit_delay_steps` steps before (1: the previous step's). Above 1
  /// the outputs and sensitivities of the pending actions are kept until their credit arrives (episode
  /// state: begin_episode() and restore() drop them, and state() does not hold them).
  int credit_delay_steps = 1;
};

struct FirlStepResult {
  LearnerStatus status = LearnerStatus::kOk;
  double reinforcement = 0.0;  ///< r(t) used for this step's update (critic or external)
  double sigma = 0.0;          ///< σ of the noise in the action just emitted
  bool updated = false;        ///< false on an episode's first step (no previous action to credit)
  double update_norm = 0.0;    ///< ‖ΔW‖_F applied
};

/// Everything a checkpoint holds (see checkpoint.h).
struct FirlLearnerState {
  Eigen::MatrixXd weights;                        ///< N×Q
  Eigen::VectorXd y, mu, h;                       ///< N
  Eigen::MatrixXd sensitivities;                  ///< N×(N·Q)
  double positive_sum = 0.0, negative_sum = 0.0;  ///< eq. (8) sums
  double baseline = 0.0;                          ///< r̄ (kSrv)
  double last_sigma = 0.0;                        ///< σ of the last emitted action
  bool has_previous_action = false;
  long long step_count = 0;
  LearnerStatus status = LearnerStatus::kOk;
  std::string divergence_reason;
};

class FirlLearner {
 public:
  /// Builds the network and draws its initial weights from `rng`. Throws std::invalid_argument for a
  /// bad config (η ≤ 0, σ < 0, β ∉ (0, 1], limits ≤ 0) or a critic without exactly 2 inputs.
  FirlLearner(const FirlConfig& config, FuzzyCritic critic, std::mt19937_64& rng);

  /// One FIRL step (see the file comment). x: M network inputs; err_px: e(t) ≥ 0; derr_px: Δe(t) =
  /// e(t) − e(t−1) (pass 0 on an episode's first step). Returns kDiverged (and leaves W as it was before
  /// the offending update) when the update or the outputs are not finite or max |w| exceeds the limit.
  /// Throws LearnerDivergedError if called again after that; std::invalid_argument on size mismatch.
  FirlStepResult step(const Eigen::Ref<const Eigen::VectorXd>& x, double err_px, double derr_px,
                      std::mt19937_64& rng, std::optional<double> external_reinforcement = std::nullopt);

  /// Starts an episode: network state and eq. (8) sums to 0, no previous action; weights and the
  /// kSrv baseline are kept.
  void begin_episode();

  /// The K outputs emitted by the last step (noise included), in (−1, 1) + noise for tanh.
  Eigen::VectorBlock<const Eigen::VectorXd> outputs() const { return drnn_.outputs(); }
  LearnerStatus status() const { return status_; }
  const std::string& divergence_reason() const { return divergence_reason_; }
  long long step_count() const { return step_count_; }
  const Drnn& drnn() const { return drnn_; }
  const FirlConfig& config() const { return config_; }
  FuzzyCritic& critic() { return critic_; }

  FirlLearnerState state() const;
  /// Restores a state (dimensions must match; throws std::invalid_argument otherwise).
  void restore(const FirlLearnerState& state);

 private:
  void diverge(const std::string& reason);
  /// The update crediting a pending action (credit_delay_steps > 1) into delta_w_.
  struct PendingAction {
    Eigen::VectorXd y, mu;  // K outputs emitted and their means
    double sigma = 0;
    Eigen::MatrixXd z;  // K×(N·Q) sensitivities of the outputs
  };
  void delayed_weight_change(const PendingAction& a, double r);
  // The stages of step(); each returns false once the learner diverged.
  void check_step_call(const Eigen::Ref<const Eigen::VectorXd>& x) const;  // throws on misuse
  bool reinforce(const Eigen::Ref<const Eigen::VectorXd>& x, double err_px, double derr_px,
                 std::optional<double> external_reinforcement, FirlStepResult& result);
  bool credit_earlier_action(double r, FirlStepResult& result);  // eq. (10), (13) or the kSrv rule
  void srv_weight_change(double r);                              // kSrv update into delta_w_
  bool apply_weight_change(FirlStepResult& result);              // clip, apply, check |w|
  bool emit_action(const Eigen::Ref<const Eigen::VectorXd>& x, double r, std::mt19937_64& rng,
                   FirlStepResult& result);  // σ (eq. 8), forward step (eq. 7, 12)

  FirlConfig config_;
  FuzzyCritic critic_;
  Drnn drnn_;
  SigmaSchedule sigma_schedule_;
  Eigen::MatrixXd delta_w_;  // N×Q scratch
  Eigen::VectorXd signal_;   // K scratch: E_k (paper) or (y_k − μ_k)/σ (srv)
  double baseline_ = 0.0;
  double last_sigma_ = 0.0;
  bool has_previous_action_ = false;
  std::deque<PendingAction> pending_;  // credit_delay_steps > 1: the actions whose credit is still to come
  long long step_count_ = 0;
  LearnerStatus status_ = LearnerStatus::kOk;
  std::string divergence_reason_;
};

/// Eq. (13), for tests and tools: out = η · r · Σ_k E_k z^k with E_k = |1 − r| · y_k (eq. 10), k < K,
/// y and z from `net`'s last step. out is resized to N×Q (allocation only if its size differs).
void paper_weight_change(const Drnn& net, double r, double learning_rate, Eigen::MatrixXd& out);

}  // namespace vsgrasp::learning
