// A float's bit pattern and back: for tests that compare results bit for bit.
#pragma once

#include <cstdint>
#include <cstring>

namespace fbc::testing {

inline std::uint32_t float_bits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

// The bits of a REAL value that the engine hands out as a double.
inline std::uint32_t real_bits(double v) { return float_bits(static_cast<float>(v)); }

inline float float_from_bits(std::uint32_t b) {
  float f;
  std::memcpy(&f, &b, sizeof f);
  return f;
}

}  // namespace fbc::testing
