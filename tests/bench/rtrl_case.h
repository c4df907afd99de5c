// The RTRL benchmark case both bench_rtrl and bench_all time: the paper's net (N = 30 units, M = 8
// inputs, K = 5 outputs, tanh) with weights drawn from N(0, 0.1²), 256 fixed input vectors, and one RTRL
// step = forward + sensitivities (Drnn::step, eq. 7 and 12) + the paper's update (eq. 10, 13) applied.
// Its floor is the one product eq. (12) cannot avoid, W_uu·Z (N×N times N×(N·Q)), as one Eigen GEMM.
#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "learning/drnn.h"

namespace vsgrasp::bench {

struct RtrlCase {
  /// Seeded (1): the same net and inputs every run.
  explicit RtrlCase(learning::InputCoupling coupling);

  /// Forward + sensitivities on input i mod 256, σ = 0.1 (eq. 7, 12).
  void step(int i) { net.step(xs[static_cast<std::size_t>(i) % xs.size()], 0.1, rng); }
  /// The paper's weight change (eq. 10, 13; r = 0.3, η = 1e-9) added to W.
  void update();
  /// step(i) then update(): one whole RTRL step.
  void rtrl_step(int i) {
    step(i);
    update();
  }

  std::mt19937_64 rng;
  std::vector<Eigen::VectorXd> xs;  // 256 inputs of M values, N(0, 0.5²)
  learning::Drnn net;
  Eigen::MatrixXd dw;  // N×Q scratch of the update
};

/// The floor: out = W_uu · Z, W_uu and Z copied from `net` (N×N and N×(N·Q)).
struct RtrlProductFloor {
  explicit RtrlProductFloor(const learning::Drnn& net);
  void run() { out.noalias() = w_uu * z; }

  Eigen::MatrixXd w_uu, z, out;
};

}  // namespace vsgrasp::bench
