#include "tests/bench/kalman_floor.h"

namespace vsgrasp::bench {

KalmanFloor::KalmanFloor(const perception::CornerPredictor& predictor) {
  const Eigen::RowVector3d row = predictor.model().one_step_row();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) a_[i][j] = predictor.model().A(i, j);
    g_[i] = predictor.steady_state_gain()(i);
    row_[i] = row(i);
  }
}

void KalmanFloor::update(const std::array<double, 8>& y, std::array<double, 8>& predicted) {
  for (int c = 0; c < 8; ++c) {
    double* x = x_[c];
    // time update, eq. (1) mean
    const double p0 = a_[0][0] * x[0] + a_[0][1] * x[1] + a_[0][2] * x[2];
    const double p1 = a_[1][0] * x[0] + a_[1][1] * x[1] + a_[1][2] * x[2];
    const double p2 = a_[2][0] * x[0] + a_[2][1] * x[1] + a_[2][2] * x[2];
    // measurement update, eq. (3)
    const double innovation = y[c] - p0;
    x[0] = p0 + g_[0] * innovation;
    x[1] = p1 + g_[1] * innovation;
    x[2] = p2 + g_[2] * innovation;
    // one-step-ahead prediction, eq. (6)
    predicted[c] = row_[0] * x[0] + row_[1] * x[1] + row_[2] * x[2];
  }
}

}  // namespace vsgrasp::bench
