#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("LN: natural logarithm, substitute and flag for X <= 0", "[blocks][LN]") {
  BlockHarness b("LN", 0.001);
  b.step();
  CHECK(b.get("Y") == 0.0);  // default X = 1
  CHECK(b.get("QF") == 0);
  b.set("X", M_E);
  b.step();
  CHECK(b.get("Y") == Approx(1.0).epsilon(1e-7));
  b.set("X", 0.0);
  b.step();
  CHECK(b.get("Y") == Approx(-3.4028234663852886e38));
  CHECK(b.get("QF") == 1);
  b.set("X", -5.0);
  b.step();
  CHECK(b.get("Y") == Approx(-3.4028234663852886e38));
  CHECK(b.get("QF") == 1);
}
