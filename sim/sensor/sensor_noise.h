// Shot and read noise of an 8-bit sensor, then quantisation. The noise of grey level x [DN] is Gaussian
// with variance x / gain (Poisson shot noise of x·gain electrons, in its Gaussian limit) + (read / gain)².
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "sim/sensor/sensor_spec.h"

namespace vsgrasp::sensor {

/// A pool of standard normal draws, quantised to 1/16 σ in an int8 (±7.9σ), filled once per episode from
/// its seed; each frame reads a window at a random offset. Two frames thus see shifted copies of one
/// noise field: independent of the image content, but not of each other (docs/sensor.md).
class SensorNoise {
 public:
  /// `values_per_frame`: channels × pixels of one frame; the pool holds 8 frames' worth (≥ 2²⁰).
  SensorNoise(const SensorSpec& spec, std::size_t values_per_frame, std::uint64_t seed);

  /// dst[i] = quantise(src[i] + σ(src[i]) · z), z from the pool; src may equal dst (n ≤ values_per_frame
  /// then). Vectorised (one sqrt per value, no table lookup; AVX2 where the CPU has it).
  void apply(const std::uint8_t* src, std::uint8_t* dst, std::size_t n);

 private:
  float shot_dn_per_dn_ = 0;  // shot-noise variance per grey level [DN² / DN] = 1 / gain
  float read_var_dn2_ = 0;    // read-noise variance [DN²]
  std::vector<std::int8_t> pool_;
  std::vector<std::uint8_t> scratch_;  // the output of an in-place call (the loop assumes no aliasing)
  std::mt19937_64 rng_;
};

}  // namespace vsgrasp::sensor
