// The floor of the Kalman update of 8 coordinates: the arithmetic of one steady-state frame of
// perception::CornerPredictor (eq. 1, 3, 6 per coordinate) on plain arrays, nothing else: no track
// bookkeeping, time checks, visibility flags or output struct. Same A, G and eq. (6) row as the predictor.
#pragma once

#include <array>

#include "perception/kalman_predictor.h"

namespace vsgrasp::bench {

class KalmanFloor {
 public:
  /// Copies A, the steady-state gain G and eq. (6)'s row from `predictor`; states start at 0.
  explicit KalmanFloor(const perception::CornerPredictor& predictor);

  /// One frame: per coordinate c, X- = A X; X = X- + G (y[c] − X-_0); predicted[c] = [1 Ts Ts²/2] X.
  void update(const std::array<double, 8>& y, std::array<double, 8>& predicted);

 private:
  double a_[3][3];
  double g_[3];
  double row_[3];
  double x_[8][3] = {};
};

}  // namespace vsgrasp::bench
