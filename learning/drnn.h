#pragma once
/// \file
/// Dynamic recurrent neural network of stochastic units, paper eq. (7), with real-time recurrent learning
/// (RTRL, Williams & Zipser 1989) sensitivities, eq. (12).
///
/// N units, fully connected; M external inputs; the first K units are the outputs. One step consumes the
/// input x(t) and produces the next outputs (eq. 7 with its time indices):
///   v(t)   = [y(t); x(t)]                              (N+M), or y(t) alone with InputCoupling::kDirect
///   h(t)   = W v(t)            (+ x(t) on units 0..M−1 with kDirect)                    eq. (7)
///   μ(t+1) = f(h(t)),  y(t+1) = μ(t+1) + Λ(σ),  Λ ~ N(0, σ²) per unit                    eq. (7)
///   z^i_pq(t+1) = ∂y_i(t+1)/∂w_pq = f'(h_i(t)) [δ_ip v_q(t) + Σ_j w_ij z^j_pq(t)]         eq. (12)
/// (eq. 12's inner sum is over units j; the paper's "z^i" inside the sum is a typo for z^j). The noise is
/// additive and independent of W, so z is also ∂μ/∂w; v holds the outputs actually emitted (noise
/// included), as eq. (12) has y_q(t−1). RTRL's usual approximation applies: z is carried across weight
/// changes.
///
/// Storage: W is N×Q (Q = N+M weighted, Q = N direct), column-major; weight w_pq has flat index
/// p + q·N. The sensitivities are one N×(N·Q) matrix Z with Z(k, p + q·N) = z^k_pq, so eq. (12) is a
/// single product diag(f'(h))·(W_uu·Z) plus a rank-one Kronecker term. All buffers are allocated in the
/// constructor; step() allocates nothing.
#include <Eigen/Dense>

#include <random>
#include <string>

#include "common/enum_names.h"

namespace vsgrasp::learning {

/// f of eq. (7).
enum class Activation { kTanh, kLogistic };

/// How x(t) enters eq. (7).
enum class InputCoupling {
  kWeighted,  ///< h = W [y; x]: every unit sees every input through trained weights (Williams & Zipser).
  kDirect,    ///< h = W y + x on units 0..M−1, unweighted: eq. (7) read literally (needs M ≤ N).
};

inline constexpr EnumNames<Activation, 2> kActivationNames{
    "activation", {{{Activation::kTanh, "tanh"}, {Activation::kLogistic, "logistic"}}}};
inline constexpr EnumNames<InputCoupling, 2> kInputCouplingNames{
    "input coupling", {{{InputCoupling::kWeighted, "weighted"}, {InputCoupling::kDirect, "direct"}}}};

const char* to_string(Activation a);
const char* to_string(InputCoupling c);
/// Inverse of to_string; throws std::invalid_argument naming the text and the allowed names.
Activation activation_from_string(const std::string& s);
InputCoupling input_coupling_from_string(const std::string& s);

struct DrnnConfig {
  int n_units = 30;   ///< N (paper: 30)
  int n_inputs = 8;   ///< M (paper: 8, x and y error of 4 corners)
  int n_outputs = 5;  ///< K ≤ N (paper: 5 joints); units 0..K−1
  Activation activation = Activation::kTanh;
  InputCoupling input_coupling = InputCoupling::kWeighted;
};

class Drnn {
 public:
  /// Throws std::invalid_argument for N < 1, M < 0, K < 1, K > N, or kDirect with M > N.
  explicit Drnn(const DrnnConfig& config);

  const DrnnConfig& config() const { return config_; }
  int n_units() const { return config_.n_units; }
  int n_inputs() const { return config_.n_inputs; }
  int n_outputs() const { return config_.n_outputs; }
  /// Q: number of columns of W (N+M weighted, N direct).
  int n_columns() const { return static_cast<int>(w_.cols()); }
  /// N·Q, the number of trainable weights.
  int n_weights() const { return static_cast<int>(w_.size()); }

  /// Draws every weight from N(0, stddev²); rows of the output units are set to 0 when
  /// `zero_output_rows` (outputs then start at f(0)). Throws std::invalid_argument if stddev < 0.
  void randomize_weights(std::mt19937_64& rng, double stddev, bool zero_output_rows = false);
  /// Sets y, μ, h and Z to 0 (the start of an episode); weights are kept.
  void reset_state();

  /// One step of eq. (7) and (12) with noise Λ_i ~ N(0, σ_i²), σ_i = sigma for every unit, or for the
  /// output units only when `noise_on_outputs_only`. x: M values. Throws std::invalid_argument on size
  /// mismatch or sigma < 0.
  void step(const Eigen::Ref<const Eigen::VectorXd>& x, double sigma, std::mt19937_64& rng,
            bool noise_on_outputs_only = false);
  /// The same step with the noise given explicitly (N values, 0 for none). Also used by tests.
  void step_with_noise(const Eigen::Ref<const Eigen::VectorXd>& x,
                       const Eigen::Ref<const Eigen::VectorXd>& noise);

  /// Adds ΔW (N×Q) to W. Throws std::invalid_argument on size mismatch.
  void apply_weight_change(const Eigen::Ref<const Eigen::MatrixXd>& delta_w);
  /// Replaces W (N×Q). Throws std::invalid_argument on size mismatch.
  void set_weights(const Eigen::Ref<const Eigen::MatrixXd>& w);
  /// Replaces the dynamic state (y, μ, h: N; Z: N×(N·Q)). Throws std::invalid_argument on size mismatch.
  void set_state(const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& mu,
                 const Eigen::Ref<const Eigen::VectorXd>& h, const Eigen::Ref<const Eigen::MatrixXd>& z);

  const Eigen::MatrixXd& weights() const { return w_; }
  /// y: all N unit outputs emitted by the last step (noise included).
  const Eigen::VectorXd& y() const { return y_; }
  /// μ = f(h): the noise-free part of y.
  const Eigen::VectorXd& mu() const { return mu_; }
  /// h of the last step (N).
  const Eigen::VectorXd& h() const { return h_; }
  /// The K network outputs y_0..y_{K−1}.
  Eigen::VectorBlock<const Eigen::VectorXd> outputs() const { return y_.head(config_.n_outputs); }
  /// Z, N×(N·Q): Z(k, p + q·N) = ∂y_k/∂w_pq after the last step.
  const Eigen::MatrixXd& sensitivities() const { return z_; }
  /// The noise added in the last step (N).
  const Eigen::VectorXd& last_noise() const { return noise_; }

 private:
  DrnnConfig config_;
  Eigen::MatrixXd w_;  // N×Q
  Eigen::VectorXd y_, mu_, h_, noise_, fprime_;
  Eigen::VectorXd v_;       // Q: [y(t); x(t)]
  Eigen::MatrixXd z_;       // N×(N·Q)
  Eigen::MatrixXd z_next_;  // N×(N·Q) scratch
};

}  // namespace vsgrasp::learning
