#include "perception/kalman_predictor.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace vsgrasp::perception {

void validate(const KalmanConfig& c) {
  auto positive = [](double v, const char* name, const char* unit) {
    if (!(std::isfinite(v) && v > 0.0))
      throw KalmanError(std::string("KalmanConfig::") + name + " must be finite and > 0, got " +
                        std::to_string(v) + " " + unit);
  };
  positive(c.ts_s, "ts_s", "s");
  positive(c.process_std_pxps2, "process_std_pxps2", "px/s^2");
  positive(c.measurement_std_px, "measurement_std_px", "px");
  positive(c.initial_velocity_std_pxps, "initial_velocity_std_pxps", "px/s");
  positive(c.initial_accel_std_pxps2, "initial_accel_std_pxps2", "px/s^2");
  if (c.max_missed_frames < 0)
    throw KalmanError("KalmanConfig::max_missed_frames must be >= 0, got " +
                      std::to_string(c.max_missed_frames));
}

CaKalman1d::CaKalman1d(const CaModel* model, const KalmanConfig* config, const Eigen::Vector3d* steady_gain)
    : model_(model), config_(config), g_(*steady_gain) {}

void CaKalman1d::initialise(double y_px) {
  x_ << y_px, 0.0, 0.0;
  const double v = config_->measurement_std_px, sv = config_->initial_velocity_std_pxps,
               sa = config_->initial_accel_std_pxps2;
  p_ = Eigen::Vector3d(v * v, sv * sv, sa * sa).asDiagonal();
}

void CaKalman1d::predict(double u_px) {
  // X-(k) = A X^(k-1) + [u 0 0]^T, eq. (1) without the noise
  x_ = model_->A * x_;
  x_(0) += u_px;
  if (config_->mode == KalmanGainMode::kTimeVarying) {
    const double w = config_->process_std_pxps2 * config_->process_std_pxps2;
    p_ = model_->A * p_ * model_->A.transpose() + model_->B * w * model_->B.transpose();
  }
}

void CaKalman1d::correct(double y_px) {
  const double v = config_->measurement_std_px * config_->measurement_std_px;
  if (config_->mode == KalmanGainMode::kTimeVarying) {
    // G = P- C^T (C P- C^T + V)^-1, equal to eq. (4) with the a-posteriori P; Joseph form for P+
    g_ = kalman_gain(*model_, p_, v);
    const Eigen::Matrix3d i_gc = Eigen::Matrix3d::Identity() - g_ * model_->C;
    p_ = i_gc * p_ * i_gc.transpose() + g_ * v * g_.transpose();
  }
  // eq. (3): X^(k) = A X^(k-1) + G (y(k) - C A X^(k-1)); x_ already holds A X^(k-1) (+ ego input)
  x_ += g_ * (y_px - model_->C * x_);
}

double CaKalman1d::one_step_prediction() const { return model_->one_step_row() * x_; }  // eq. (6)

int CornerPrediction::num_tracked() const {
  int n = 0;
  for (bool t : tracked) n += t ? 1 : 0;
  return n;
}

CornerPredictor::CornerPredictor(const KalmanConfig& config) : config_(config) {
  validate(config_);
  model_ = CaModel::make(config_.ts_s);
  gain_ = perception::steady_state_gain(model_, config_.process_std_pxps2 * config_.process_std_pxps2,
                                        config_.measurement_std_px * config_.measurement_std_px);
  for (auto& f : filters_) f = CaKalman1d(&model_, &config_, &gain_);
  reset();
}

void CornerPredictor::reset() {
  out_ = CornerPrediction{};
  missed_.fill(0);
  has_time_ = false;
}

const CornerPrediction& CornerPredictor::update(const CornerMeasurement& m,
                                                const Eigen::Matrix<double, 8, 1>& ego_shift_px) {
  if (!std::isfinite(m.time_s)) throw KalmanError("CornerPredictor::update: measurement time is not finite");
  int steps = 1;
  if (has_time_) {
    const double dt = m.time_s - out_.time_s;
    if (!(dt > 0.0))
      throw KalmanError("CornerPredictor::update: time must increase, got " + std::to_string(m.time_s) +
                        " s after " + std::to_string(out_.time_s) + " s; call reset() for a new episode");
    steps = std::max(1, static_cast<int>(std::lround(dt / config_.ts_s)));
  }
  has_time_ = true;
  out_.time_s = m.time_s;
  for (int i = 0; i < kNumCorners; ++i) {
    const bool visible = m.visible[i] && m.px[i].allFinite();
    out_.measured[i] = visible;
    if (out_.tracked[i]) {
      // time update(s); a gap of n frames counts n-1 missed frames
      for (int s = 0; s < steps; ++s)
        for (int a = 0; a < 2; ++a) filters_[2 * i + a].predict(s == 0 ? ego_shift_px(2 * i + a) : 0.0);
      missed_[i] += steps - 1;
      if (visible) {
        for (int a = 0; a < 2; ++a) filters_[2 * i + a].correct(m.px[i](a));
        missed_[i] = 0;
      } else {
        ++missed_[i];
      }
      // the track is lost after too many frames without a measurement: re-initialise from the next one
      if (missed_[i] > config_.max_missed_frames) out_.tracked[i] = false;
    } else if (visible) {
      for (int a = 0; a < 2; ++a) filters_[2 * i + a].initialise(m.px[i](a));
      out_.tracked[i] = true;
      missed_[i] = 0;
    }
    if (out_.tracked[i]) {
      for (int a = 0; a < 2; ++a) {
        const CaKalman1d& f = filters_[2 * i + a];
        out_.position_px[i](a) = f.state()(0);
        out_.velocity_pxps[i](a) = f.state()(1);
        out_.predicted_px[i](a) = f.one_step_prediction();
      }
    }
  }
  return out_;
}

}  // namespace vsgrasp::perception
