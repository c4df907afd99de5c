#include "tests/bench/rtrl_case.h"

#include "learning/firl_learner.h"

namespace vsgrasp::bench {
namespace {

std::vector<Eigen::VectorXd> inputs(std::mt19937_64& rng, int m) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<Eigen::VectorXd> xs(256, Eigen::VectorXd(m));
  for (auto& x : xs)
    for (int i = 0; i < m; ++i) x(i) = 0.5 * normal(rng);
  return xs;
}

}  // namespace

RtrlCase::RtrlCase(learning::InputCoupling coupling)
    : rng(1), xs(inputs(rng, 8)), net(learning::DrnnConfig{30, 8, 5, learning::Activation::kTanh, coupling}) {
  net.randomize_weights(rng, 0.1);
  dw.resize(net.n_units(), net.n_columns());
}

void RtrlCase::update() {
  learning::paper_weight_change(net, 0.3, 1e-9, dw);
  net.apply_weight_change(dw);
}

RtrlProductFloor::RtrlProductFloor(const learning::Drnn& net)
    : w_uu(net.weights().leftCols(net.n_units())),
      z(net.sensitivities()),
      out(net.n_units(), net.n_weights()) {}

}  // namespace vsgrasp::bench
