// Standard normal draws that are the same on every standard library: inverse-CDF sampling from a table of
// 65 536 equal-probability quantiles, indexed by 16 uniform random bits (tails cut at ±4.3σ).
#pragma once

#include <array>

namespace vsgrasp {

/// q[i] = Φ⁻¹((i + ½) / 65 536), by bisection on Φ(x) = erfc(−x/√2)/2 (computed once, thread-safe).
const std::array<float, 65536>& normal_quantiles();

}  // namespace vsgrasp
