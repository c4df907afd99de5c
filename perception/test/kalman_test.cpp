// Kalman predictor (paper section 2): model matrices, discrete Riccati solution, the must-shows (noise-free
// CA trajectory, 0.5 px noise, steady-state gain vs the iterated recursion), missed frames, re-init, ego
// input.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "perception/kalman_model.h"
#include "perception/kalman_predictor.h"

namespace vsgrasp::perception {
namespace {

double rel_diff(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).norm() / b.norm(); }

// DARE residual: P - (A (P - P C^T (C P C^T + V)^-1 C P) A^T + B W B^T), relative to |P|
double dare_residual(const CaModel& m, const Eigen::Matrix3d& p, double w, double v) {
  const Eigen::Matrix3d rhs =
      m.A * posterior_covariance(m, p, v) * m.A.transpose() + m.B * w * m.B.transpose();
  return (p - rhs).cwiseAbs().maxCoeff() / p.cwiseAbs().maxCoeff();
}

CornerMeasurement all_visible(double t, const Eigen::Matrix<double, 8, 1>& s) {
  CornerMeasurement m;
  m.time_s = t;
  for (int i = 0; i < kNumCorners; ++i) {
    m.px[i] = s.segment<2>(2 * i);
    m.visible[i] = true;
  }
  return m;
}

// A constant-acceleration image trajectory for the 8 coordinates: s(t) = s0 + v t + a t^2 / 2.
struct CaTrajectory {
  Eigen::Matrix<double, 8, 1> s0, v, a;
  CaTrajectory() {
    s0 << 100, 120, 180, 118, 182, 200, 98, 202;
    v << 20, -10, 15, 5, -8, 12, 0, 30;
    a << 1.0, -0.5, 0.2, 2.0, -1.5, 0.0, 0.7, -2.0;
  }
  Eigen::Matrix<double, 8, 1> at(double t) const { return s0 + v * t + 0.5 * a * t * t; }
};

TEST(KalmanModel, MatricesAreThoseOfEq1And2) {
  const double ts = 0.02;
  const CaModel m = CaModel::make(ts);
  Eigen::Matrix3d a;
  a << 1, ts, ts * ts / 2, 0, 1, ts, 0, 0, 1;
  EXPECT_EQ(m.A, a);
  EXPECT_EQ(m.B, Eigen::Vector3d(ts * ts / 2, ts, 1));
  EXPECT_EQ(m.C, Eigen::RowVector3d(1, 0, 0));
  // eq. (6): [1 Ts Ts^2/2]
  EXPECT_EQ(m.one_step_row(), Eigen::RowVector3d(1, ts, ts * ts / 2));
  // the CA model propagates an exact parabola exactly
  const Eigen::Vector3d x(3.0, 2.0, -4.0);
  const Eigen::Vector3d next = m.A * x;
  EXPECT_NEAR(next(0), 3.0 + 2.0 * ts - 2.0 * ts * ts, 1e-15);
  EXPECT_NEAR(next(1), 2.0 - 4.0 * ts, 1e-15);
  EXPECT_THROW(CaModel::make(0.0), KalmanError);
  EXPECT_THROW(CaModel::make(std::nan("")), KalmanError);
}

TEST(KalmanModel, SteadyStateGainEqualsFixedPointOfIteratedRiccati) {
  const CaModel m = CaModel::make(0.02);
  for (const double w_std : {0.5, 2.0, 20.0, 200.0}) {
    for (const double v_std : {0.1, 0.5, 2.0}) {
      const double w = w_std * w_std, v = v_std * v_std;
      const Eigen::Matrix3d p_sda = solve_dare_doubling(m, w, v);
      const RiccatiIteration it = iterate_riccati(m, w, v, Eigen::Matrix3d::Zero());
      ASSERT_TRUE(it.converged) << "W std " << w_std << " V std " << v_std;
      const Eigen::Vector3d g_sda = steady_state_gain(m, w, v);
      const Eigen::Vector3d g_it = kalman_gain(m, it.p_prior, v);
      EXPECT_LT(rel_diff(g_sda, g_it), 1e-9) << "W std " << w_std << " V std " << v_std << "\n"
                                             << g_sda.transpose() << "\n"
                                             << g_it.transpose();
      EXPECT_LT(dare_residual(m, p_sda, w, v), 1e-12);
      // same fixed point from a different start (it is the unique stabilising solution)
      const RiccatiIteration it2 = iterate_riccati(m, w, v, 1e4 * Eigen::Matrix3d::Identity());
      EXPECT_LT(rel_diff(kalman_gain(m, it2.p_prior, v), g_sda), 1e-9);
      // the closed loop (I - G C) A is stable
      const Eigen::Matrix3d closed = (Eigen::Matrix3d::Identity() - g_sda * m.C) * m.A;
      EXPECT_LT(closed.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
    }
  }
}

TEST(KalmanModel, Eq4WithPosteriorCovarianceEqualsInnovationFormGain) {
  const CaModel m = CaModel::make(0.02);
  const double w = 4.0, v = 0.25;
  const Eigen::Matrix3d p_prior = solve_dare_doubling(m, w, v);
  const Eigen::Vector3d g_eq4 = posterior_covariance(m, p_prior, v) * m.C.transpose() / v;  // eq. (4)
  EXPECT_LT(rel_diff(g_eq4, kalman_gain(m, p_prior, v)), 1e-12);
}

TEST(KalmanModel, BadNoiseThrows) {
  const CaModel m = CaModel::make(0.02);
  EXPECT_THROW(solve_dare_doubling(m, 0.0, 1.0), KalmanError);
  EXPECT_THROW(solve_dare_doubling(m, 1.0, -1.0), KalmanError);
  EXPECT_THROW(iterate_riccati(m, 1.0, std::nan(""), Eigen::Matrix3d::Zero()), KalmanError);
  KalmanConfig c;
  c.ts_s = -1;
  EXPECT_THROW(CornerPredictor{c}, KalmanError);
  c = {};
  c.max_missed_frames = -1;
  EXPECT_THROW(CornerPredictor{c}, KalmanError);
}

TEST(KalmanPredictor, TimeVaryingGainConvergesToSteadyStateGain) {
  KalmanConfig c;
  c.mode = KalmanGainMode::kTimeVarying;
  CornerPredictor p(c);
  const CaTrajectory traj;
  for (int k = 0; k < 3000; ++k) p.update(all_visible(k * c.ts_s, traj.at(k * c.ts_s)));
  for (int i = 0; i < 8; ++i) EXPECT_LT(rel_diff(p.filter(i).last_gain(), p.steady_state_gain()), 1e-9);
}

// Must-show: noise-free CA trajectory -> one-step prediction error < 1e-6 px after convergence.
TEST(KalmanPredictor, NoiseFreeConstantAccelerationIsPredictedExactly) {
  for (const auto mode : {KalmanGainMode::kSteadyState, KalmanGainMode::kTimeVarying}) {
    KalmanConfig c;
    c.mode = mode;
    CornerPredictor p(c);
    const CaTrajectory traj;
    double max_err_late = 0.0;
    for (int k = 0; k < 2500; ++k) {
      const double t = k * c.ts_s;
      const CornerPrediction& out = p.update(all_visible(t, traj.at(t)));
      if (k < 1500) continue;  // convergence (the slowest filter pole is ~0.98 per frame here)
      const Eigen::Matrix<double, 8, 1> next = traj.at(t + c.ts_s);
      for (int i = 0; i < kNumCorners; ++i)
        max_err_late =
            std::max(max_err_late, (out.predicted_px[i] - next.segment<2>(2 * i)).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(max_err_late, 1e-6) << (mode == KalmanGainMode::kSteadyState ? "steady" : "time-varying");
  }
}

// Must-show: with 0.5 px measurement noise, one-step prediction RMS is below the measurement noise.
TEST(KalmanPredictor, OneStepPredictionRmsBelowMeasurementNoise) {
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> noise(0.0, 0.5);
  for (const auto mode : {KalmanGainMode::kSteadyState, KalmanGainMode::kTimeVarying}) {
    KalmanConfig c;
    c.mode = mode;
    c.measurement_std_px = 0.5;
    CornerPredictor p(c);
    const CaTrajectory traj;
    double sum_sq_pred = 0.0, sum_sq_meas = 0.0;
    int n = 0;
    for (int k = 0; k < 3000; ++k) {
      const double t = k * c.ts_s;
      Eigen::Matrix<double, 8, 1> y = traj.at(t);
      for (int j = 0; j < 8; ++j) y(j) += noise(rng);
      const CornerPrediction& out = p.update(all_visible(t, y));
      if (k < 500) continue;
      const Eigen::Matrix<double, 8, 1> truth_next = traj.at(t + c.ts_s);
      for (int i = 0; i < kNumCorners; ++i) {
        sum_sq_pred += (out.predicted_px[i] - truth_next.segment<2>(2 * i)).squaredNorm();
        sum_sq_meas += (y.segment<2>(2 * i) - traj.at(t).segment<2>(2 * i)).squaredNorm();
        n += 2;
      }
    }
    const double rms_pred = std::sqrt(sum_sq_pred / n), rms_meas = std::sqrt(sum_sq_meas / n);
    EXPECT_NEAR(rms_meas, 0.5, 0.02);
    EXPECT_LT(rms_pred, 0.5);
    EXPECT_LT(rms_pred, 0.6 * rms_meas);  // a clear margin, not a near miss
  }
}

// A slowly weaving (not constant-acceleration) trajectory: the filter still predicts better than the noise.
TEST(KalmanPredictor, SinusoidalMotionPredictedBelowNoise) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.5);
  CornerPredictor p;
  const double ts = p.config().ts_s, w = 2 * M_PI * 0.2, amp = 20.0;
  double sum_sq = 0.0;
  int n = 0;
  for (int k = 0; k < 2500; ++k) {
    const double t = k * ts;
    Eigen::Matrix<double, 8, 1> y, next;
    for (int j = 0; j < 8; ++j) {
      y(j) = 200 + 10 * j + amp * std::sin(w * t + j) + noise(rng);
      next(j) = 200 + 10 * j + amp * std::sin(w * (t + ts) + j);
    }
    const CornerPrediction& out = p.update(all_visible(t, y));
    if (k < 500) continue;
    for (int i = 0; i < kNumCorners; ++i, n += 2)
      sum_sq += (out.predicted_px[i] - next.segment<2>(2 * i)).squaredNorm();
  }
  EXPECT_LT(std::sqrt(sum_sq / n), 0.5);
}

TEST(KalmanPredictor, MissedMeasurementsArePredictedOnlyAndTracksReinitialise) {
  KalmanConfig c;
  c.max_missed_frames = 5;
  CornerPredictor p(c);
  const CaTrajectory traj;
  int k = 0;
  for (; k < 2000; ++k) p.update(all_visible(k * c.ts_s, traj.at(k * c.ts_s)));
  // corner 1 disappears for 5 frames: predicted only, still on the (noise-free) trajectory
  for (int j = 0; j < 5; ++j, ++k) {
    CornerMeasurement m = all_visible(k * c.ts_s, traj.at(k * c.ts_s));
    m.visible[1] = false;
    m.px[1] = Eigen::Vector2d(-1e9, 1e9);  // garbage must not be used
    const CornerPrediction& out = p.update(m);
    EXPECT_TRUE(out.tracked[1]);
    EXPECT_FALSE(out.measured[1]);
    EXPECT_LT((out.position_px[1] - traj.at(k * c.ts_s).segment<2>(2)).norm(), 1e-6);
    EXPECT_LT((out.predicted_px[1] - traj.at((k + 1) * c.ts_s).segment<2>(2)).norm(), 1e-6);
  }
  // the 6th missed frame exceeds max_missed_frames: the track is dropped
  {
    CornerMeasurement m = all_visible(k * c.ts_s, traj.at(k * c.ts_s));
    m.visible[1] = false;
    EXPECT_FALSE(p.update(m).tracked[1]);
    EXPECT_TRUE(p.last().tracked[0]);
    ++k;
  }
  // next measurement re-initialises it: x = y, x' = 0
  const CornerPrediction& out = p.update(all_visible(k * c.ts_s, traj.at(k * c.ts_s)));
  EXPECT_TRUE(out.tracked[1]);
  EXPECT_EQ(out.position_px[1], traj.at(k * c.ts_s).segment<2>(2));
  EXPECT_EQ(out.velocity_pxps[1], Eigen::Vector2d::Zero());
  EXPECT_EQ(p.filter(2).state(), Eigen::Vector3d(traj.at(k * c.ts_s)(2), 0, 0));
  // reset drops everything
  p.reset();
  EXPECT_EQ(p.last().num_tracked(), 0);
}

TEST(KalmanPredictor, FrameGapRunsSeveralTimeUpdates) {
  CornerPredictor p;
  const CaTrajectory traj;
  const double ts = p.config().ts_s;
  int k = 0;
  for (; k < 2000; ++k) p.update(all_visible(k * ts, traj.at(k * ts)));
  k += 2;  // two frames dropped
  const CornerPrediction& out = p.update(all_visible(k * ts, traj.at(k * ts)));
  EXPECT_LT((out.predicted_px[0] - traj.at((k + 1) * ts).segment<2>(0)).norm(), 1e-6);
  EXPECT_THROW(p.update(all_visible(k * ts, traj.at(k * ts))), KalmanError);  // time must increase
}

// The ego input: a static target seen by a moving camera. Raw coordinates move (camera motion), but with
// the camera's own image shift given, the velocity state is the target's (zero) and eq. (6) predicts
// "camera stopped" = the current position.
TEST(KalmanPredictor, EgoShiftInputSeparatesCameraMotionFromTargetMotion) {
  CornerPredictor with_ego, raw;
  const double ts = with_ego.config().ts_s;
  Eigen::Matrix<double, 8, 1> s = CaTrajectory().s0, ego_vel;
  ego_vel << 30, -20, 30, -20, 30, -20, 30, -20;  // px/s from the camera's motion
  const Eigen::Matrix<double, 8, 1> target_vel = Eigen::Matrix<double, 8, 1>::Constant(5.0);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Matrix<double, 8, 1> ego =
        k == 0 ? Eigen::Matrix<double, 8, 1>::Zero().eval() : (ego_vel * ts).eval();
    if (k > 0) s += ego + target_vel * ts;
    with_ego.update(all_visible(k * ts, s), ego);
    raw.update(all_visible(k * ts, s));
  }
  for (int i = 0; i < kNumCorners; ++i) {
    EXPECT_LT((with_ego.last().velocity_pxps[i] - target_vel.segment<2>(2 * i)).norm(), 1e-6);
    EXPECT_LT((raw.last().velocity_pxps[i] - (ego_vel + target_vel).segment<2>(2 * i)).norm(), 1e-6);
    EXPECT_LT((with_ego.last().predicted_px[i] - (s + target_vel * ts).segment<2>(2 * i)).norm(), 1e-6);
  }
}

}  // namespace
}  // namespace vsgrasp::perception
