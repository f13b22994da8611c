#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("ATAN gives radians in (-π/2, π/2)", "[blocks][ATAN]") {
  BlockHarness b("ATAN", 0.001);
  b.set("X", 1.0);
  b.step();
  CHECK(b.get("Y") == Approx(M_PI / 4).margin(1e-7));
  b.set("X", -3e38);
  b.step();
  CHECK(b.get("Y") == Approx(-M_PI / 2).margin(1e-7));
}
