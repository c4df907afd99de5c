#include "sim/sensor/sensor_noise.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/normal_quantiles.h"

namespace vsgrasp::sensor {

SensorNoise::SensorNoise(const SensorSpec& spec, std::size_t values_per_frame, std::uint64_t seed)
    : rng_(seed ^ 0xbb67ae8584caa73bULL) {
  if (!(spec.gain_e_per_dn > 0) || !(spec.read_noise_e >= 0) || !std::isfinite(spec.read_noise_e))
    throw std::invalid_argument("SensorNoise: gain_e_per_dn must be > 0 and read_noise_e >= 0");
  shot_dn_per_dn_ = spec.shot_noise ? static_cast<float>(1.0 / spec.gain_e_per_dn) : 0.0f;
  const double read_dn = spec.read_noise_e / spec.gain_e_per_dn;
  read_var_dn2_ = static_cast<float>(read_dn * read_dn);
  const std::array<float, 65536>& q = normal_quantiles();
  pool_.resize(std::max<std::size_t>(8 * values_per_frame, std::size_t{1} << 20));
  scratch_.resize(values_per_frame);
  std::uint64_t word = 0;
  int left = 0;
  for (auto& z : pool_) {
    if (left == 0) {
      word = rng_();
      left = 4;
    }
    z = static_cast<std::int8_t>(std::clamp(std::lround(16.0f * q[word & 0xffffu]), -127L, 127L));
    word >>= 16;
    --left;
  }
}

namespace {

// dst[i] = quantise(src[i] + sqrt(src[i]·shot + read) · z[i]/16). Branch-free so that GCC vectorises it
// (this file is built with -fno-math-errno for the sqrt); cloned for AVX2 and picked at run time. Both
// clones give the same bytes: mul, add, sqrt and the conversions are exact IEEE operations either way,
// and no FMA is enabled.
__attribute__((target_clones("avx2", "default"))) void add_noise_quantise(const std::uint8_t* __restrict src,
                                                                          std::uint8_t* __restrict dst,
                                                                          const std::int8_t* __restrict z,
                                                                          std::size_t n, float shot,
                                                                          float read) {
  for (std::size_t i = 0; i < n; ++i) {
    const float x = src[i];
    const float sigma = std::sqrt(x * shot + read);
    // round half up, then clamp in integers (a float select would not vectorise under -ftrapping-math);
    // truncation of a negative y + ½ gives ≤ 0, which the clamp sends to 0 as well
    const int r = static_cast<int>(x + sigma * (0.0625f * z[i]) + 0.5f);
    dst[i] = static_cast<std::uint8_t>(std::min(std::max(r, 0), 255));
  }
}

}  // namespace

void SensorNoise::apply(const std::uint8_t* src, std::uint8_t* dst, std::size_t n) {
  if (n > pool_.size()) throw std::invalid_argument("SensorNoise::apply: frame larger than the pool");
  const std::int8_t* z = pool_.data() + rng_() % (pool_.size() - n + 1);
  if (src == dst) {
    if (n > scratch_.size()) throw std::invalid_argument("SensorNoise::apply: in place on more than a frame");
    add_noise_quantise(src, scratch_.data(), z, n, shot_dn_per_dn_, read_var_dn2_);  // no aliasing
    std::copy(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(n), dst);
  } else {
    add_noise_quantise(src, dst, z, n, shot_dn_per_dn_, read_var_dn2_);
  }
}

}  // namespace vsgrasp::sensor
