#include <catch2/catch.hpp>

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
