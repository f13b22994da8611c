// PLI20: polyline (characteristic) with 20 interpolation points.
// The algorithm, inline so that natively compiled charts (engine/native.hpp)
// inline it too; pli20.cpp registers the type.
#pragma once

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks::pli20 {

inline constexpr int kPoints = 20;
enum : int { X = 0, A1 = 1, B1 = A1 + kPoints, Y = B1 + kPoints };

inline void step(BlockIo& io) {
  const float x = io.real(X);
  float y = io.real(B1 + kPoints - 1);  // beyond the last point: hold B20
  if (x <= io.real(A1)) {
    y = io.real(B1);
  } else {
    for (int k = 0; k + 1 < kPoints; ++k) {
      const float a0 = io.real(A1 + k), a1 = io.real(A1 + k + 1);
      if (x < a1) {
        // Halves keep the differences finite when the points span the whole REAL range;
        // the weighted form keeps the result between B(k) and B(k+1).
        const float t = (x * 0.5f - a0 * 0.5f) / (a1 * 0.5f - a0 * 0.5f);
        y = io.real(B1 + k) * (1.0f - t) + io.real(B1 + k + 1) * t;
        break;
      }
    }
  }
  io.set_real(Y, finite(y));
}

}  // namespace fbc::blocks::pli20
