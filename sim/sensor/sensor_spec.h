// What the simulated camera sensor does to a rendered image (camera.sensor.* in a scenario, docs/sensor.md),
// applied in this order: exposure-time motion blur, lens distortion, shot + read noise, 8-bit quantisation.
#pragma once

#include <array>

namespace vsgrasp::sensor {

/// OpenCV's radial-tangential model (k1, k2, p1, p2, k3) on normalised coordinates (x, y), r² = x² + y²:
/// x_d = x (1 + k1 r² + k2 r⁴ + k3 r⁶) + 2 p1 x y + p2 (r² + 2x²), y_d likewise with p1 ↔ p2.
struct LensDistortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
  bool any() const { return k1 != 0 || k2 != 0 || p1 != 0 || p2 != 0 || k3 != 0; }
  std::array<double, 5> coefficients() const { return {k1, k2, p1, p2, k3}; }
};

struct SensorSpec {
  /// Exposure time [s]: the image integrates the scene's motion over [t − exposure_s, t]. 0 = no blur.
  double exposure_s = 0.0;
  LensDistortion distortion;
  /// Poisson shot noise of the collected electrons (grey level × gain_e_per_dn), by its Gaussian limit.
  bool shot_noise = false;
  /// Electrons per grey level (8-bit digital number); full scale = 255 × gain_e_per_dn electrons.
  double gain_e_per_dn = 20.0;
  /// Gaussian read noise [electrons]; in grey levels it is read_noise_e / gain_e_per_dn.
  double read_noise_e = 0.0;

  bool any_noise() const { return shot_noise || read_noise_e > 0; }
  bool any() const { return exposure_s > 0 || distortion.any() || any_noise(); }
};

}  // namespace vsgrasp::sensor
