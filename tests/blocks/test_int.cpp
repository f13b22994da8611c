#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("INT ramps at TA/TI per cycle and stops at LU with QU", "[blocks][INT]") {
  BlockHarness b("INT", 0.001);
  b.set("X", 2.0);
  b.set("TI", 0.1);
  b.set("LU", 1.0);
  b.set("LL", -1.0);
  b.step(10);
  // 10 cycles of (0.001/0.1)*2 = 0.02 each
  CHECK(b.get("Y") == Approx(0.2).epsilon(1e-6));
  CHECK(b.get("QU") == 0);
  b.step(100);
  CHECK(b.get("Y") == 1.0);
  CHECK(b.get("QU") == 1);
}

TEST_CASE("INT sums in float32 as the converter does", "[blocks][INT]") {
  BlockHarness b("INT", 0.001);
  b.set("X", 1e-4);
  b.set("TI", 0.001);  // gain TA/TI = 1
  b.step(1000000);
  float y = 0.0f;
  for (int k = 0; k < 1000000; ++k) y = y + 1.0f * 1e-4f;
  CHECK(b.get("Y") == static_cast<double>(y));
  CHECK(std::abs(b.get("Y") - 100.0) > 1e-3);  // a double sum would land at 100.0
}
