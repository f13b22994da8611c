#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("MUL multiplies with unused inputs 1 and saturates", "[blocks][MUL]") {
  BlockHarness b("MUL", 0.001);
  b.set("X1", 2.5);
  b.set("X2", -4.0);
  b.step();
  CHECK(b.get("Y") == -10.0);
  b.set("X1", 1e30);
  b.set("X2", 1e30);
  b.step();
  CHECK(b.get("Y") == Approx(3.4028234663852886e38));
  b.set("X3", -1.0);
  b.step();
  CHECK(b.get("Y") == Approx(-3.4028234663852886e38));
}

TEST_CASE("MUL_I and MUL_D saturate with QF and keep the sign", "[blocks][MUL]") {
  BlockHarness i("MUL_I", 0.001);
  i.set("X1", 200);
  i.set("X2", -150);
  i.step();
  CHECK(i.get("Y") == -30000);
  CHECK(i.get("QF") == 0);
  i.set("X3", 2);
  i.step();
  CHECK(i.get("Y") == -32768);
  CHECK(i.get("QF") == 1);
  i.set("X4", -1);
  i.step();
  CHECK(i.get("Y") == 32767);
  CHECK(i.get("QF") == 1);
  i.set("X4", 0);  // a zero factor wins over any overflow
  i.step();
  CHECK(i.get("Y") == 0);
  CHECK(i.get("QF") == 0);

  BlockHarness d("MUL_D", 0.001);
  for (const char* x : {"X1", "X2", "X3", "X4"}) d.set(x, -2147483648.0);
  d.step();
  CHECK(d.get("Y") == 2147483647);  // (-2^31)^4 > 0
  CHECK(d.get("QF") == 1);
  d.set("X1", 46341);
  d.set("X2", 46340);
  d.set("X3", 1);
  d.set("X4", 1);
  d.step();
  CHECK(d.get("Y") == 46341.0 * 46340.0);
  CHECK(d.get("QF") == 0);
}
