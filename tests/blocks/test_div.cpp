#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "blocks/div.hpp"
#include "tests/support/float_bits.hpp"

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

namespace {
constexpr double kRealMax = 3.4028234663852886e38;
}

TEST_CASE("DIV gives quotient, integer part and remainder", "[blocks][DIV]") {
  BlockHarness b("DIV", 0.001);
  b.set("X1", 7.5);
  b.set("X2", -2.0);
  b.step();
  CHECK(b.get("Y") == -3.75);
  CHECK(b.get("YIN") == -3.0);
  CHECK(b.get("YMOD") == 1.5);  // 7.5 - (-3)·(-2)
  CHECK(b.get("QF") == 0);
  b.set("X1", 1.0);
  b.set("X2", 3.0);
  b.step();
  CHECK(b.get("Y") == static_cast<double>(1.0f / 3.0f));  // float32 quotient, not the double one
  CHECK(b.get("Y") != 1.0 / 3.0);
}

TEST_CASE("DIV by zero gives the range limit by sign, 0/0 keeps the output, both flagged", "[blocks][DIV]") {
  BlockHarness b("DIV", 0.001);
  b.set("X1", 6.0);
  b.set("X2", 4.0);
  b.step();
  CHECK(b.get("Y") == 1.5);
  b.set("X1", 0.0);
  b.set("X2", 0.0);
  b.step();
  CHECK(b.get("Y") == 1.5);
  CHECK(b.get("QF") == 1);
  b.set("X1", -2.0);
  b.step();
  CHECK(b.get("Y") == Approx(-kRealMax));
  CHECK(b.get("QF") == 1);
  b.set("X1", 2.0);
  b.step();
  CHECK(b.get("Y") == Approx(kRealMax));
  CHECK(b.get("YMOD") == 0.0);
  b.set("X2", 1.0);
  b.step();
  CHECK(b.get("Y") == 2.0);
  CHECK(b.get("QF") == 0);
  // a quotient beyond the REAL range saturates and is flagged
  b.set("X1", 1e30);
  b.set("X2", 1e-30);
  b.step();
  CHECK(b.get("Y") == Approx(kRealMax));
  CHECK(b.get("QF") == 1);
}

TEST_CASE("DIV_I and DIV_D: truncating division, zero divisor and MIN/-1", "[blocks][DIV]") {
  BlockHarness i("DIV_I", 0.001);
  i.set("X1", -7);
  i.set("X2", 2);
  i.step();
  CHECK(i.get("Y") == -3);
  CHECK(i.get("YMOD") == -1);
  CHECK(i.get("QF") == 0);
  i.set("X2", 0);
  i.step();
  CHECK(i.get("Y") == -32768);
  CHECK(i.get("QF") == 1);
  i.set("X1", 5);
  i.step();
  CHECK(i.get("Y") == 32767);
  i.set("X1", 0);
  i.step();
  CHECK(i.get("Y") == 32767);  // 0/0: unchanged
  CHECK(i.get("QF") == 1);
  i.set("X1", -32768);
  i.set("X2", -1);
  i.step();
  CHECK(i.get("Y") == 32767);
  CHECK(i.get("QF") == 1);

  BlockHarness d("DIV_D", 0.001);
  d.set("X1", 2000000001);
  d.set("X2", 1000);
  d.step();
  CHECK(d.get("Y") == 2000000);
  CHECK(d.get("YMOD") == 1);
  d.set("X1", -2147483648.0);
  d.set("X2", 0);
  d.step();
  CHECK(d.get("Y") == -2147483648.0);
  CHECK(d.get("QF") == 1);
}

namespace {

bool same_float(float a, float b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return fbc::testing::float_bits(a) == fbc::testing::float_bits(b);
}


}  // namespace

TEST_CASE("DIV's remainder is std::fmod's, bit for bit, on random and boundary operands", "[blocks][DIV]") {
  using fbc::blocks::div::fmod_exact;
  std::size_t checked = 0, fast = 0;
  const auto check = [&](float x1, float x2) {
    const float want = std::fmod(x1, x2), got = fmod_exact(x1, x2);
    if (!same_float(got, want)) FAIL("fmod(" << x1 << ", " << x2 << "): " << got << ", not " << want);
    ++checked;
    fast += std::isfinite(x1) && std::isfinite(x2) && x2 != 0 && std::fabs(x1 / static_cast<double>(x2)) < 16777216.0;
  };
  std::mt19937 rng(19);
  // Any bit patterns: every exponent, subnormals, INF and NaN among them.
  for (int k = 0; k < 2'000'000; ++k) check(fbc::testing::float_from_bits(static_cast<std::uint32_t>(rng())),
                                    fbc::testing::float_from_bits(static_cast<std::uint32_t>(rng())));
  // Operands of near exponents, where the fast path runs: quotients from 0 to 2^24 and just beyond.
  std::uniform_real_distribution<float> mant(1.0f, 2.0f);
  std::uniform_int_distribution<int> exp(-140, 120), gap(-3, 26), sign(0, 1);
  for (int k = 0; k < 2'000'000; ++k) {
    const int e = exp(rng);
    const float x2 = std::ldexp(mant(rng), e) * (sign(rng) ? -1.0f : 1.0f);
    const float x1 = std::ldexp(mant(rng), e + gap(rng)) * (sign(rng) ? -1.0f : 1.0f);
    check(x1, x2);
  }
  // Quotients at and next to whole numbers (the rounded division reaching the next integer),
  // zero remainders (their sign is x1's), and the edges.
  for (int k = 0; k < 200'000; ++k) {
    const float x2 = std::ldexp(mant(rng), exp(rng) / 4) * (sign(rng) ? -1.0f : 1.0f);
    const float n = static_cast<float>(std::uniform_int_distribution<int>(0, 1 << 24)(rng)) * (sign(rng) ? -1 : 1);
    const float x1 = n * x2;
    for (const float v : {x1, std::nextafter(x1, 0.0f), std::nextafter(x1, 2 * x1 + 1), -x1}) check(v, x2);
  }
  constexpr float big = std::numeric_limits<float>::max(), tiny = std::numeric_limits<float>::denorm_min(),
                  inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  for (const float a : {0.0f, -0.0f, 1.0f, -1.0f, 7.5f, -7.5f, big, -big, tiny, -tiny, 3.0f * tiny, inf, -inf, nan,
                        16777216.0f, 16777217.0f, 33554432.0f})
    for (const float b : {0.0f, -0.0f, 1.0f, -1.0f, 2.0f, -2.0f, 0.1f, big, -big, tiny, -tiny, inf, -inf, nan})
      check(a, b);
  CHECK(checked > 4'800'000);
  CHECK(fast > 2'500'000);  // most of them took the fast path
}
