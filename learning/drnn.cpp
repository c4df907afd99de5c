#include "learning/drnn.h"

#include <stdexcept>

namespace vsgrasp::learning {
namespace {

std::string dims(Eigen::Index r, Eigen::Index c) { return std::to_string(r) + "x" + std::to_string(c); }

void check_size(const char* what, Eigen::Index got, Eigen::Index expected) {
  if (got != expected) {
    throw std::invalid_argument(std::string("Drnn: ") + what + ": expected " + std::to_string(expected) +
                                " values, got " + std::to_string(got));
  }
}

void check_dims(const char* what, Eigen::Index r, Eigen::Index c, Eigen::Index er, Eigen::Index ec) {
  if (r != er || c != ec) {
    throw std::invalid_argument(std::string("Drnn: ") + what + ": expected " + dims(er, ec) + ", got " +
                                dims(r, c));
  }
}

}  // namespace

const char* to_string(Activation a) { return to_name(kActivationNames, a); }
const char* to_string(InputCoupling c) { return to_name(kInputCouplingNames, c); }

Activation activation_from_string(const std::string& s) { return from_name(kActivationNames, s); }

InputCoupling input_coupling_from_string(const std::string& s) { return from_name(kInputCouplingNames, s); }

Drnn::Drnn(const DrnnConfig& config) : config_(config) {
  const int n = config.n_units, m = config.n_inputs, k = config.n_outputs;
  if (n < 1 || m < 0 || k < 1 || k > n) {
    throw std::invalid_argument("Drnn: need N >= 1, M >= 0, 1 <= K <= N; got N=" + std::to_string(n) +
                                " M=" + std::to_string(m) + " K=" + std::to_string(k));
  }
  if (config.input_coupling == InputCoupling::kDirect && m > n) {
    throw std::invalid_argument("Drnn: direct input coupling needs M <= N, got M=" + std::to_string(m) +
                                " N=" + std::to_string(n) + " (use InputCoupling::kWeighted)");
  }
  const int q = config.input_coupling == InputCoupling::kWeighted ? n + m : n;
  w_ = Eigen::MatrixXd::Zero(n, q);
  y_ = mu_ = h_ = noise_ = fprime_ = Eigen::VectorXd::Zero(n);
  v_ = Eigen::VectorXd::Zero(q);
  z_ = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(n) * q);
  z_next_ = z_;
}

void Drnn::randomize_weights(std::mt19937_64& rng, double stddev, bool zero_output_rows) {
  if (!(stddev >= 0.0))
    throw std::invalid_argument("Drnn::randomize_weights: stddev must be >= 0, got " +
                                std::to_string(stddev));
  std::normal_distribution<double> normal(0.0, 1.0);
  // column-major order, so the draw sequence is part of the documented layout
  for (Eigen::Index j = 0; j < w_.cols(); ++j)
    for (Eigen::Index i = 0; i < w_.rows(); ++i) w_(i, j) = stddev * normal(rng);
  if (zero_output_rows) w_.topRows(config_.n_outputs).setZero();
}

void Drnn::reset_state() {
  y_.setZero();
  mu_.setZero();
  h_.setZero();
  noise_.setZero();
  fprime_.setZero();
  v_.setZero();
  z_.setZero();
}

void Drnn::step(const Eigen::Ref<const Eigen::VectorXd>& x, double sigma, std::mt19937_64& rng,
                bool noise_on_outputs_only) {
  if (!(sigma >= 0.0))
    throw std::invalid_argument("Drnn::step: sigma must be >= 0, got " + std::to_string(sigma));
  std::normal_distribution<double> normal(0.0, 1.0);
  const int noisy = noise_on_outputs_only ? config_.n_outputs : config_.n_units;
  for (int i = 0; i < config_.n_units; ++i)
    noise_(i) = (i < noisy && sigma > 0.0) ? sigma * normal(rng) : 0.0;
  step_with_noise(x, noise_);
}

void Drnn::step_with_noise(const Eigen::Ref<const Eigen::VectorXd>& x,
                           const Eigen::Ref<const Eigen::VectorXd>& noise) {
  const int n = config_.n_units, m = config_.n_inputs;
  check_size("step: x", x.size(), m);
  check_size("step: noise", noise.size(), n);
  const Eigen::Index q = w_.cols();

  // eq. (7): h(t) = W v(t), v(t) = [y(t); x(t)] (weighted) or y(t) (+x on units 0..M-1, direct)
  v_.head(n) = y_;
  if (config_.input_coupling == InputCoupling::kWeighted) v_.tail(m) = x;
  h_.noalias() = w_ * v_;
  if (config_.input_coupling == InputCoupling::kDirect) h_.head(m) += x;

  // eq. (7): μ = f(h), y = μ + Λ(σ); f' for eq. (12)
  if (config_.activation == Activation::kTanh) {
    mu_.array() = h_.array().tanh();
    fprime_.array() = 1.0 - mu_.array().square();
  } else {
    mu_.array() = 1.0 / (1.0 + (-h_.array()).exp());
    fprime_.array() = mu_.array() * (1.0 - mu_.array());
  }
  if (noise.data() != noise_.data()) noise_ = noise;
  y_ = mu_ + noise_;

  // eq. (12): Z(t+1) = diag(f'(h)) (W_uu Z(t) + [δ_ip v_q]) — old Z, old v
  z_next_.noalias() = w_.leftCols(n) * z_;
  for (Eigen::Index c = 0; c < q; ++c) z_next_.middleCols(c * n, n).diagonal().array() += v_(c);
  z_next_.array().colwise() *= fprime_.array();
  z_.swap(z_next_);
}

void Drnn::apply_weight_change(const Eigen::Ref<const Eigen::MatrixXd>& delta_w) {
  check_dims("apply_weight_change", delta_w.rows(), delta_w.cols(), w_.rows(), w_.cols());
  w_ += delta_w;
}

void Drnn::set_weights(const Eigen::Ref<const Eigen::MatrixXd>& w) {
  check_dims("set_weights", w.rows(), w.cols(), w_.rows(), w_.cols());
  w_ = w;
}

void Drnn::set_state(const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& mu,
                     const Eigen::Ref<const Eigen::VectorXd>& h, const Eigen::Ref<const Eigen::MatrixXd>& z) {
  check_size("set_state: y", y.size(), y_.size());
  check_size("set_state: mu", mu.size(), mu_.size());
  check_size("set_state: h", h.size(), h_.size());
  check_dims("set_state: Z", z.rows(), z.cols(), z_.rows(), z_.cols());
  y_ = y;
  mu_ = mu;
  h_ = h;
  z_ = z;
  noise_ = y_ - mu_;
}

}  // namespace vsgrasp::learning
