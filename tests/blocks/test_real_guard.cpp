// The DCC rule for REAL outputs (blocks/real_guard.hpp): never NaN, never ±INF.
// finite() is written for speed (one test on the usual path); checked here
// against the rule spelled out, on the special values and on every exponent.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "blocks/real_guard.hpp"
#include "tests/support/float_bits.hpp"

using fbc::blocks::finite;

namespace {

constexpr float kMax = std::numeric_limits<float>::max();

// The rule as DCC states it: NaN becomes the substitute, overflow saturates.
float rule(float v, float substitute) {
  if (std::isnan(v)) return substitute;
  if (v > kMax) return kMax;
  if (v < -kMax) return -kMax;
  return v;
}

std::uint32_t bits(float f) { return fbc::testing::float_bits(f); }
float from_bits(std::uint32_t b) { return fbc::testing::float_from_bits(b); }

}  // namespace

TEST_CASE("finite: special values", "[real_guard]") {
  const float inf = std::numeric_limits<float>::infinity();
  CHECK(finite(inf) == kMax);
  CHECK(finite(-inf) == -kMax);
  CHECK(finite(std::numeric_limits<float>::quiet_NaN()) == 0.0f);
  CHECK(finite(-std::numeric_limits<float>::quiet_NaN(), 7.5f) == 7.5f);
  CHECK(finite(kMax) == kMax);
  CHECK(finite(-kMax) == -kMax);
  CHECK(bits(finite(-0.0f)) == bits(-0.0f));  // −0 is kept
  CHECK(finite(std::numeric_limits<float>::denorm_min()) == std::numeric_limits<float>::denorm_min());
}

TEST_CASE("finite: the rule's bits on every sign and exponent and random mantissas", "[real_guard]") {
  std::mt19937 rng(20261215);
  for (std::uint32_t sign = 0; sign < 2; ++sign)
    for (std::uint32_t exp = 0; exp < 256; ++exp)
      for (int k = 0; k < 64; ++k) {
        const std::uint32_t mant = k == 0 ? 0u : k == 1 ? 0x7fffffu : rng() & 0x7fffffu;
        const float v = from_bits(sign << 31 | exp << 23 | mant);
        INFO(std::hexfloat << v);
        CHECK(bits(finite(v, -1.5f)) == bits(rule(v, -1.5f)));
      }
}
