#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("ADD sums four REAL inputs in float32", "[blocks][ADD]") {
  BlockHarness b("ADD", 0.001);
  b.set("X1", 1.5);
  b.set("X2", -0.25);
  b.set("X4", 100.0);
  b.step();
  CHECK(b.get("Y") == 101.25);  // exact in float32
  // 1e8 + 1 is not representable in float32: the 1 is lost, as on the converter
  b.set("X1", 1e8);
  b.set("X2", 1.0);
  b.set("X4", 0.0);
  b.step();
  CHECK(b.get("Y") == 1e8);
}

TEST_CASE("ADD saturates at the REAL range instead of INF", "[blocks][ADD]") {
  BlockHarness b("ADD", 0.001);
  b.set("X1", 3e38);
  b.set("X2", 3e38);
  b.step();
  CHECK(b.get("Y") == Approx(3.4028234663852886e38));
  b.set("X1", -3e38);
  b.set("X2", -3e38);
  b.step();
  CHECK(b.get("Y") == Approx(-3.4028234663852886e38));
}

TEST_CASE("ADD_I saturates at the INT range and flags QF", "[blocks][ADD]") {
  BlockHarness b("ADD_I", 0.001);
  b.set("X1", 30000);
  b.set("X2", 2767);
  b.step();
  CHECK(b.get("Y") == 32767);
  CHECK(b.get("QF") == 0);
  b.set("X2", 2768);
  b.step();
  CHECK(b.get("Y") == 32767);
  CHECK(b.get("QF") == 1);
  b.set("X1", -30000);
  b.set("X2", -3000);
  b.step();
  CHECK(b.get("Y") == -32768);
  CHECK(b.get("QF") == 1);
  // the sum is exact before saturating: an intermediate overflow that comes back is no overflow
  b.set("X1", 30000);
  b.set("X2", 30000);
  b.set("X3", -30000);
  b.step();
  CHECK(b.get("Y") == 30000);
  CHECK(b.get("QF") == 0);
}

TEST_CASE("ADD_D saturates at the DINT range and flags QF", "[blocks][ADD]") {
  BlockHarness b("ADD_D", 0.001);
  b.set("X1", 2147483647);
  b.set("X2", 1);
  b.step();
  CHECK(b.get("Y") == 2147483647);
  CHECK(b.get("QF") == 1);
  b.set("X1", -2147483648.0);
  b.set("X2", 5);
  b.step();
  CHECK(b.get("Y") == -2147483643);
  CHECK(b.get("QF") == 0);
}
