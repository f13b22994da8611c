#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("SUB subtracts in float32 and saturates", "[blocks][SUB]") {
  BlockHarness b("SUB", 0.001);
  b.set("X1", 10.5);
  b.set("X2", 0.25);
  b.step();
  CHECK(b.get("Y") == 10.25);
  b.set("X1", -3e38);
  b.set("X2", 3e38);
  b.step();
  CHECK(b.get("Y") == Approx(-3.4028234663852886e38));
}

TEST_CASE("SUB_I and SUB_D saturate with QF", "[blocks][SUB]") {
  BlockHarness i("SUB_I", 0.001);
  i.set("X1", -32768);
  i.set("X2", 1);
  i.step();
  CHECK(i.get("Y") == -32768);
  CHECK(i.get("QF") == 1);
  i.set("X1", 100);
  i.set("X2", 300);
  i.step();
  CHECK(i.get("Y") == -200);
  CHECK(i.get("QF") == 0);

  BlockHarness d("SUB_D", 0.001);
  d.set("X1", 0);
  d.set("X2", -2147483648.0);  // -MIN does not fit
  d.step();
  CHECK(d.get("Y") == 2147483647);
  CHECK(d.get("QF") == 1);
}
