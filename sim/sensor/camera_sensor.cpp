#include "sim/sensor/camera_sensor.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "sim/sensor/motion_blur.h"

namespace vsgrasp::sensor {

Eigen::Vector2d exposure_shift_px(const Eigen::Vector2d& now_px, const Eigen::Vector2d& previous_px,
                                  double frame_period_s, double exposure_s) {
  if (!(frame_period_s > 0)) return Eigen::Vector2d::Zero();
  return (previous_px - now_px) * (exposure_s / frame_period_s);
}

CameraSensor::CameraSensor(const PinholeIntrinsics& k, const SensorSpec& spec, std::uint64_t seed)
    : k_(k), spec_(spec) {
  check_intrinsics(k);
  if (!(spec.exposure_s >= 0) || !std::isfinite(spec.exposure_s))
    throw std::invalid_argument("CameraSensor: exposure_s must be finite and >= 0");
  if (spec.distortion.any()) lens_.emplace(k, spec.distortion);
  if (spec.any_noise()) noise_.emplace(spec, static_cast<std::size_t>(k.width) * k.height * 3, seed);
}

void CameraSensor::apply(std::vector<std::uint8_t>& rgb, const Eigen::Vector2d& exposure_shift) {
  const std::size_t n = static_cast<std::size_t>(k_.width) * k_.height * 3;
  if (rgb.size() != n)
    throw std::invalid_argument("CameraSensor::apply: image size differs from the camera's");
  cv::Mat image(k_.height, k_.width, CV_8UC3, rgb.data());
  const cv::Mat* current = &image;
  if (spec_.exposure_s > 0 && apply_motion_blur(*current, exposure_shift, blurred_)) current = &blurred_;
  if (lens_) {
    lens_->apply(*current, distorted_);
    current = &distorted_;
  }
  if (noise_) {
    noise_->apply(current->data, rgb.data(), n);
  } else if (current != &image) {
    std::memcpy(rgb.data(), current->data, n);
  }
}

}  // namespace vsgrasp::sensor
