// DIV, DIV_I, DIV_D: the algorithm, inline so that natively compiled charts
// (engine/native.hpp) inline it too; div.cpp registers the types.
#pragma once

#include <cmath>
#include <limits>

#include "blocks/typed.hpp"

namespace fbc::blocks::div {

enum : int { X1, X2, Y, YIN, YMOD, QF };  // the integer forms have no YIN: indices below shift by one
enum : int { kIntYMOD = 3, kIntQF = 4 };

// std::fmod(x1, x2), bit for bit, without the C library's loop where the quotient is below 2^24
// (glibc's fmodf subtracts bit by bit: about a hundred instructions, the price of a few blocks).
// In double, trunc(x1 / x2) is the truncated quotient: x1 − n·x2 is a multiple of x2's ulp, so a
// quotient below a whole n < 2^24 lies at least 2^-24 below it, 2^-48 of n, far beyond the
// division's rounding (2^-53). Then n·x2 (24 × 24 bits) and x1 − n·x2 (a multiple of x2's ulp
// below |x2|) are exact, so the remainder is the float fmod returns; a zero takes x1's sign, as
// fmod's does.
inline float fmod_exact(float x1, float x2) {
  const double a = x1, b = x2;
  const double d = a / b;
  if (std::fabs(d) < 16777216.0 && std::fabs(x2) <= std::numeric_limits<float>::max()) [[likely]] {
    const double r = a - std::trunc(d) * b;
    return r == 0 ? std::copysign(0.0f, x1) : static_cast<float>(r);
  }
  return std::fmod(x1, x2);  // NaN, INF, X2 = 0, quotients of 2^24 and beyond
}

inline void step_real(BlockIo& io) {
  const float x1 = io.real(X1), x2 = io.real(X2);
  if (x2 == 0.0f) {
    io.set_bool(QF, true);
    if (x1 == 0.0f) return;  // 0/0: the outputs keep their values
    const float lim = x1 > 0.0f ? std::numeric_limits<float>::max() : -std::numeric_limits<float>::max();
    io.set_real(Y, lim);
    io.set_real(YIN, lim);
    io.set_real(YMOD, 0.0f);
    return;
  }
  const float q = x1 / x2;
  const float y = finite(q);
  io.set_real(Y, y);
  io.set_real(YIN, std::trunc(y));
  io.set_real(YMOD, fmod_exact(x1, x2));  // exact, |YMOD| < |X2|, sign of X1
  io.set_bool(QF, y != q);
}

template <DataType T> void step_int(BlockIo& io) {
  const std::int64_t x1 = get<T>(io, X1), x2 = get<T>(io, X2);
  io.set_bool(kIntQF, x2 == 0);
  if (x2 == 0) {
    if (x1 == 0) return;  // 0/0: the outputs keep their values
    put<T>(io, Y, x1 > 0 ? std::numeric_limits<value_t<T>>::max() : std::numeric_limits<value_t<T>>::min());
    put<T>(io, kIntYMOD, 0);
    return;
  }
  const auto r = saturate<T>(x1 / x2);  // only MIN / -1 saturates
  put<T>(io, Y, r.value);
  put<T>(io, kIntYMOD, static_cast<value_t<T>>(x1 % x2));
  io.set_bool(kIntQF, r.overflow);
}

}  // namespace fbc::blocks::div
