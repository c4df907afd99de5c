#include "learning/firl_learner.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vsgrasp::learning {

const char* to_string(LearningRule rule) { return to_name(kLearningRuleNames, rule); }

LearningRule learning_rule_from_string(const std::string& s) { return from_name(kLearningRuleNames, s); }

namespace {

void check_config(const FirlConfig& c) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("FirlConfig: " + what); };
  if (!(c.learning_rate > 0.0)) fail("learning_rate must be > 0, got " + std::to_string(c.learning_rate));
  if (!(c.constant_sigma >= 0.0))
    fail("constant_sigma must be >= 0, got " + std::to_string(c.constant_sigma));
  if (!(c.baseline_rate > 0.0 && c.baseline_rate <= 1.0))
    fail("baseline_rate must be in (0, 1], got " + std::to_string(c.baseline_rate));
  if (!(c.max_update_norm > 0.0))
    fail("max_update_norm must be > 0, got " + std::to_string(c.max_update_norm));
  if (!(c.max_abs_weight > 0.0)) fail("max_abs_weight must be > 0, got " + std::to_string(c.max_abs_weight));
  if (!(c.reinforcement_scale > 0.0))
    fail("reinforcement_scale must be > 0, got " + std::to_string(c.reinforcement_scale));
  if (c.credit_delay_steps < 1 || c.credit_delay_steps > 50)
    fail("credit_delay_steps must be 1..50, got " + std::to_string(c.credit_delay_steps));
  if (!(c.initial_weight_stddev >= 0.0))
    fail("initial_weight_stddev must be >= 0, got " + std::to_string(c.initial_weight_stddev));
}

}  // namespace

void paper_weight_change(const Drnn& net, double r, double learning_rate, Eigen::MatrixXd& out) {
  const int n = net.n_units(), k = net.n_outputs(), q = net.n_columns();
  out.resize(n, q);
  // eq. (10): E_k = |1 − r| y_k ; eq. (13): Δw_pq = η r Σ_k E_k z^k_pq  (flat index p + qN, column-major)
  Eigen::Map<Eigen::VectorXd> flat(out.data(), out.size());
  flat.noalias() = net.sensitivities().topRows(k).transpose() * (std::abs(1.0 - r) * net.outputs());
  flat *= learning_rate * r;
}

FirlLearner::FirlLearner(const FirlConfig& config, FuzzyCritic critic, std::mt19937_64& rng)
    : config_(config), critic_(std::move(critic)), drnn_(config.net), sigma_schedule_(config.sigma_schedule) {
  check_config(config);
  if (critic_.inputs().size() != 2) {
    throw std::invalid_argument("FirlLearner: the critic must have 2 inputs (e, de), got " +
                                std::to_string(critic_.inputs().size()));
  }
  drnn_.randomize_weights(rng, config.initial_weight_stddev, config.zero_output_rows);
  delta_w_ = Eigen::MatrixXd::Zero(drnn_.n_units(), drnn_.n_columns());
  signal_ = Eigen::VectorXd::Zero(drnn_.n_outputs());
}

void FirlLearner::begin_episode() {
  drnn_.reset_state();
  sigma_schedule_.reset();
  has_previous_action_ = false;
  pending_.clear();
  last_sigma_ = 0.0;
}

void FirlLearner::diverge(const std::string& reason) {
  status_ = LearnerStatus::kDiverged;
  std::ostringstream s;
  s << "learner diverged at step " << step_count_ << ": " << reason;
  divergence_reason_ = s.str();
}

// One FIRL step (Fig. 2): the critic's reinforcement r(t), the update crediting an earlier action with
// it (eq. 10, 13), then σ(t) (eq. 8) and the forward step (eq. 7, 12) that emits the next action. Each
// stage stops the step when the learner diverges.
FirlStepResult FirlLearner::step(const Eigen::Ref<const Eigen::VectorXd>& x, double err_px, double derr_px,
                                 std::mt19937_64& rng, std::optional<double> external_reinforcement) {
  check_step_call(x);
  FirlStepResult result;
  ++step_count_;
  if (reinforce(x, err_px, derr_px, external_reinforcement, result) &&
      credit_earlier_action(result.reinforcement, result))
    emit_action(x, result.reinforcement, rng, result);
  result.status = status_;
  return result;
}

void FirlLearner::check_step_call(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (status_ == LearnerStatus::kDiverged) {
    throw LearnerDivergedError("FirlLearner::step called after divergence (" + divergence_reason_ +
                               "); load a checkpoint or build a new learner");
  }
  if (x.size() != drnn_.n_inputs()) {
    throw std::invalid_argument("FirlLearner::step: x: expected " + std::to_string(drnn_.n_inputs()) +
                                " values, got " + std::to_string(x.size()));
  }
}

bool FirlLearner::reinforce(const Eigen::Ref<const Eigen::VectorXd>& x, double err_px, double derr_px,
                            std::optional<double> external_reinforcement, FirlStepResult& result) {
  // critic: r(t) from (e, Δe), or the external reinforcement
  if (!std::isfinite(err_px) || !std::isfinite(derr_px) || !x.allFinite()) {
    diverge("non-finite input (e = " + std::to_string(err_px) + " px, de = " + std::to_string(derr_px) + ")");
    return false;
  }
  const double r =
      external_reinforcement
          ? *external_reinforcement
          : std::clamp(config_.reinforcement_scale * critic_.evaluate(err_px, derr_px), -1.0, 1.0);
  result.reinforcement = r;
  if (!std::isfinite(r)) {
    diverge("non-finite reinforcement " + std::to_string(r) + " (does the critic's default fire?)");
    return false;
  }
  return true;
}

bool FirlLearner::credit_earlier_action(double r, FirlStepResult& result) {
  // credit the previous action (its outputs y and sensitivities z are still in drnn_), or the one
  // emitted credit_delay_steps before
  const bool delayed = config_.credit_delay_steps > 1;
  const bool credit =
      delayed ? static_cast<int>(pending_.size()) == config_.credit_delay_steps : has_previous_action_;
  if (!credit || config_.frozen) return true;
  if (delayed) {
    delayed_weight_change(pending_.front(), r);
  } else if (config_.rule == LearningRule::kPaper) {
    paper_weight_change(drnn_, r, config_.learning_rate, delta_w_);  // eq. (10), (13)
  } else {
    srv_weight_change(r);
  }
  if (config_.rule == LearningRule::kSrv) baseline_ += config_.baseline_rate * (r - baseline_);
  return apply_weight_change(result);
}

void FirlLearner::srv_weight_change(double r) {
  if (last_sigma_ > 0.0) {
    // SRV: Δw = η (r − r̄) Σ_k (y_k − μ_k)/σ z^k
    const int k = drnn_.n_outputs();
    signal_ = (drnn_.y().head(k) - drnn_.mu().head(k)) / last_sigma_;
    Eigen::Map<Eigen::VectorXd> flat(delta_w_.data(), delta_w_.size());
    flat.noalias() = drnn_.sensitivities().topRows(k).transpose() * signal_;
    flat *= config_.learning_rate * (r - baseline_);
  } else {
    delta_w_.setZero();
  }
}

bool FirlLearner::apply_weight_change(FirlStepResult& result) {
  // clip ‖ΔW‖_F, apply, and undo an update that leaves some |w| above the limit
  double norm = delta_w_.norm();
  if (!std::isfinite(norm)) {
    diverge("weight change is not finite (sensitivities or outputs overflowed)");
    return false;
  }
  if (norm > config_.max_update_norm) {
    delta_w_ *= config_.max_update_norm / norm;
    norm = config_.max_update_norm;
  }
  drnn_.apply_weight_change(delta_w_);
  result.updated = true;
  result.update_norm = norm;
  Eigen::Index row = 0, col = 0;
  const double max_w = drnn_.weights().cwiseAbs().maxCoeff(&row, &col);
  if (max_w > config_.max_abs_weight) {
    drnn_.apply_weight_change(-delta_w_);  // leave W as before the offending update
    std::ostringstream s;
    s << "|w(" << row << "," << col << ")| = " << max_w << " exceeds max_abs_weight "
      << config_.max_abs_weight << " (lower the learning rate or clip updates)";
    diverge(s.str());
    return false;
  }
  return true;
}

bool FirlLearner::emit_action(const Eigen::Ref<const Eigen::VectorXd>& x, double r, std::mt19937_64& rng,
                              FirlStepResult& result) {
  // σ(t): eq. (8), or constant
  double sigma = config_.sigma_from_eq8 ? sigma_schedule_.update(r) : config_.constant_sigma;
  if (config_.frozen) sigma = 0.0;

  // forward: eq. (7) and RTRL eq. (12)
  drnn_.step(x, sigma, rng, config_.noise_on_outputs_only);
  if (!drnn_.y().allFinite()) {
    diverge("network outputs are not finite");
    return false;
  }
  last_sigma_ = sigma;
  has_previous_action_ = true;
  if (config_.credit_delay_steps > 1 && !config_.frozen) {
    // keep this action's outputs and sensitivities until its credit arrives
    if (static_cast<int>(pending_.size()) == config_.credit_delay_steps) pending_.pop_front();
    const int k = drnn_.n_outputs();
    pending_.push_back({drnn_.y().head(k), drnn_.mu().head(k), sigma, drnn_.sensitivities().topRows(k)});
  }
  result.sigma = sigma;
  return true;
}

void FirlLearner::delayed_weight_change(const PendingAction& a, double r) {
  Eigen::Map<Eigen::VectorXd> flat(delta_w_.data(), delta_w_.size());
  if (config_.rule == LearningRule::kPaper) {  // eq. (10), (13) with that action's y and z
    flat.noalias() = a.z.transpose() * (std::abs(1.0 - r) * a.y);
    flat *= config_.learning_rate * r;
  } else if (a.sigma > 0.0) {
    flat.noalias() = a.z.transpose() * ((a.y - a.mu) / a.sigma);
    flat *= config_.learning_rate * (r - baseline_);
  } else {
    delta_w_.setZero();
  }
}

FirlLearnerState FirlLearner::state() const {
  FirlLearnerState s;
  s.weights = drnn_.weights();
  s.y = drnn_.y();
  s.mu = drnn_.mu();
  s.h = drnn_.h();
  s.sensitivities = drnn_.sensitivities();
  s.positive_sum = sigma_schedule_.positive_sum();
  s.negative_sum = sigma_schedule_.negative_sum();
  s.baseline = baseline_;
  s.last_sigma = last_sigma_;
  s.has_previous_action = has_previous_action_;
  s.step_count = step_count_;
  s.status = status_;
  s.divergence_reason = divergence_reason_;
  return s;
}

void FirlLearner::restore(const FirlLearnerState& s) {
  drnn_.set_weights(s.weights);
  drnn_.set_state(s.y, s.mu, s.h, s.sensitivities);
  sigma_schedule_.set_sums(s.positive_sum, s.negative_sum);
  baseline_ = s.baseline;
  last_sigma_ = s.last_sigma;
  has_previous_action_ = s.has_previous_action;
  pending_.clear();
  step_count_ = s.step_count;
  status_ = s.status;
  divergence_reason_ = s.divergence_reason;
}

}  // namespace vsgrasp::learning
