// The DCC rule for REAL outputs: never NaN, never ±INF.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace fbc::blocks {

// Largest finite REAL, as a connector default or limit (pin defaults are double).
inline constexpr double kRealMax = std::numeric_limits<float>::max();

// Overflow saturates at the largest finite float; NaN becomes the substitute.
// One test on the usual path (|v| <= max is false for NaN and beyond the
// range), so the guard costs a compare and a predicted branch per result.
inline float finite(float v, float substitute = 0.0f) {
  constexpr float kMax = std::numeric_limits<float>::max();
  if (std::fabs(v) <= kMax) [[likely]] return v;
  if (std::isnan(v)) return substitute;
  return v > 0 ? kMax : -kMax;
}

// A double result given as REAL: clamped before the narrowing, so it cannot overflow to ±INF.
inline float finite_real(double v, float substitute = 0.0f) {
  if (std::isnan(v)) return substitute;
  return static_cast<float>(std::clamp(v, -kRealMax, kRealMax));
}

}  // namespace fbc::blocks
