// bench_all's in-process compute figures: Kalman prediction of the 8 corner coordinates, one RTRL step,
// and the fuzzy critic.
#include <algorithm>
#include <array>
#include <string>

#include "learning/fuzzy_critic.h"
#include "perception/kalman_predictor.h"
#include "tests/bench/bench_sections.h"
#include "tests/bench/bench_timer.h"
#include "tests/bench/kalman_floor.h"
#include "tests/bench/rtrl_case.h"

namespace vsgrasp::bench {
namespace {

volatile double g_sink = 0;  // keeps results observable

// Four corners of a 60 px square drifting at (40, -25) px/s, all visible, one frame every Ts.
perception::CornerMeasurement corners_at(int frame, double ts_s) {
  perception::CornerMeasurement m;
  m.time_s = (frame + 1) * ts_s;
  const double du = 40.0 * m.time_s, dv = -25.0 * m.time_s;
  const double u[4] = {290, 350, 350, 290}, v[4] = {210, 210, 270, 270};
  for (int i = 0; i < 4; ++i) {
    m.px[i] = Eigen::Vector2d(u[i] + du, v[i] + dv);
    m.visible[i] = true;
  }
  return m;
}

Figure kalman_figure(const BenchSettings& s) {
  perception::CornerPredictor predictor;
  KalmanFloor floor(predictor);
  const double ts = predictor.config().ts_s;
  std::vector<double> ours, bare;
  int frame = 0;
  for (int r = 0; r < s.repetitions; ++r) {
    // the inputs are made outside the timed loops
    std::vector<perception::CornerMeasurement> ms;
    std::vector<std::array<double, 8>> ys;
    for (int i = 0; i < s.calls; ++i) {
      ms.push_back(corners_at(frame + i, ts));
      std::array<double, 8> y;
      for (int c = 0; c < 8; ++c) y[c] = ms.back().px[c / 2](c % 2);
      ys.push_back(y);
    }
    ours.push_back(
        us_per_call(s.calls, [&](int i) { g_sink = predictor.update(ms[i]).predicted_px[0].x(); }));
    std::array<double, 8> predicted;
    bare.push_back(us_per_call(s.calls, [&](int i) {
      floor.update(ys[i], predicted);
      g_sink = predicted[0];
    }));
    frame += s.calls;
  }
  const FigureLabel label{
      .key = "kalman_update",
      .name = "Kalman update, 8 coordinates",
      .unit = "us",
      .repetition = std::to_string(s.calls) + " frames of 4 visible corners (CornerPredictor::update)",
      .floor_note =
          "floor: the same steady-state filter arithmetic (eq. 1, 3, 6: A, G and the eq. 6 row "
          "copied from the predictor) on plain arrays, without track bookkeeping (kalman_floor.h)"};
  return make_figure(label, ours, bare);
}

Figure rtrl_figure(const BenchSettings& s) {
  RtrlCase rtrl(learning::InputCoupling::kWeighted);
  for (int i = 0; i < 10; ++i) rtrl.step(i);  // sensitivities away from 0
  RtrlProductFloor product(rtrl.net);
  const int calls = std::max(1, s.calls / 10);
  std::vector<double> ours, bare;
  for (int r = 0; r < s.repetitions; ++r) {
    ours.push_back(us_per_call(calls, [&](int i) { rtrl.rtrl_step(i); }));
    bare.push_back(us_per_call(calls, [&](int) { product.run(); }));
  }
  g_sink = rtrl.net.y()(0) + product.out(0, 0);
  const FigureLabel label{
      .key = "rtrl_step",
      .name = "RTRL step, 30 units",
      .unit = "us",
      .repetition = std::to_string(calls) + " steps: forward + sensitivities (eq. 7, 12) + eq. (13) update",
      .floor_note = "floor: the one product eq. (12) cannot avoid, W_uu*Z (30x30 times 30x" +
                    std::to_string(rtrl.net.n_weights()) + "), one Eigen GEMM (rtrl_case.h)"};
  Figure f = make_figure(label, ours, bare);
  f.extra["weights"] = rtrl.net.n_weights();
  return f;
}

Figure critic_figure(const BenchSettings& s) {
  learning::FuzzyCritic critic =
      learning::FuzzyCritic::from_file(std::string(VSGRASP_ASSETS_DIR) + "/critic/firl_critic.fll");
  const auto ranges = critic.inputs();  // (e, Δe), swept over their ranges
  const int calls = std::max(1, s.calls / 10);
  const auto at = [&](int i, int v) {
    const double t = ((i * (v ? 7 : 13)) % 97) / 96.0;
    return ranges[v].minimum + t * (ranges[v].maximum - ranges[v].minimum);
  };
  std::vector<double> ours;
  for (int r = 0; r < s.repetitions; ++r)
    ours.push_back(us_per_call(calls, [&](int i) { g_sink = critic.evaluate(at(i, 0), at(i, 1)); }));
  const FigureLabel label{
      .key = "fuzzy_critic",
      .name = "fuzzy critic r(e, de)",
      .unit = "us",
      .repetition = std::to_string(calls) + " evaluations over the (e, de) ranges",
      .floor_note =
          "no floor: a lookup table or a hand-written engine would be another algorithm, not the "
          "floor of fuzzylite's Mamdani inference with centroid defuzzification; absolute time (" +
          std::to_string(critic.rule_count()) + " rules)"};
  return make_figure(label, ours);
}

}  // namespace

std::vector<Figure> compute_figures(const BenchSettings& settings) {
  return {kalman_figure(settings), rtrl_figure(settings), critic_figure(settings)};
}

}  // namespace vsgrasp::bench
