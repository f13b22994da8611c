#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("COS in radians, float32", "[blocks][COS]") {
  BlockHarness b("COS", 0.001);
  b.step();
  CHECK(b.get("Y") == 1.0);
  b.set("X", M_PI / 3);
  b.step();
  CHECK(b.get("Y") == Approx(0.5).margin(1e-7));
  b.set("X", M_PI);
  b.step();
  CHECK(b.get("Y") == Approx(-1.0).margin(1e-7));
}
