// The simulated camera sensor: turns a rendered (ideal, noise-free) RGB8 image into what a camera
// delivers, in this order (docs/sensor.md): exposure-time motion blur, lens distortion, shot + read
// noise, 8-bit quantisation. Deterministic for a given seed and sequence of frames.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "common/pinhole_camera.h"
#include "sim/sensor/lens_distortion.h"
#include "sim/sensor/sensor_noise.h"
#include "sim/sensor/sensor_spec.h"

namespace vsgrasp::sensor {

/// The image motion during the exposure from two frames' views of one point: content that is at
/// `now_px` at the frame time t was at `previous_px` one `frame_period_s` earlier, so at the exposure's
/// start it lay at now + (previous − now) · exposure / period (linear motion).
Eigen::Vector2d exposure_shift_px(const Eigen::Vector2d& now_px, const Eigen::Vector2d& previous_px,
                                  double frame_period_s, double exposure_s);

class CameraSensor {
 public:
  /// Throws std::invalid_argument for a folding lens (distortion_folds), gain ≤ 0, negative read noise
  /// or exposure, or non-finite values.
  CameraSensor(const PinholeIntrinsics& k, const SensorSpec& spec, std::uint64_t seed);

  /// Applies the pipeline in place to a k.width × k.height RGB8 image (row-major, no padding).
  /// `exposure_shift` (exposure_shift_px) is the image motion during the exposure; ignored when
  /// spec.exposure_s = 0, and below kMinBlurPx.
  void apply(std::vector<std::uint8_t>& rgb, const Eigen::Vector2d& exposure_shift);

  const SensorSpec& spec() const { return spec_; }

 private:
  PinholeIntrinsics k_;
  SensorSpec spec_;
  std::optional<LensDistorter> lens_;
  std::optional<SensorNoise> noise_;
  cv::Mat blurred_, distorted_;
};

}  // namespace vsgrasp::sensor
