// The DCC rule for REAL outputs: never NaN, never ±INF.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace fbc::blocks {

// Largest finite REAL, as a connector default or limit (pin defaults are double).
inline constexpr double kRealMax = std::numeric_limits<float>::max();

// Overflow saturates at the largest finite float; NaN becomes the substitute.
inline float finite(float v, float substitute = 0.0f) {
  if (std::isnan(v)) return substitute;
  constexpr float kMax = std::numeric_limits<float>::max();
  if (v > kMax) return kMax;
  if (v < -kMax) return -kMax;
  return v;
}

// A double result given as REAL: clamped before the narrowing, so it cannot overflow to ±INF.
inline float finite_real(double v, float substitute = 0.0f) {
  if (std::isnan(v)) return substitute;
  return static_cast<float>(std::clamp(v, -kRealMax, kRealMax));
}

}  // namespace fbc::blocks
