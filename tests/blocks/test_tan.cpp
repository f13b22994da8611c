#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("TAN in radians, finite next to π/2", "[blocks][TAN]") {
  BlockHarness b("TAN", 0.001);
  b.set("X", M_PI / 4);
  b.step();
  CHECK(b.get("Y") == Approx(1.0).margin(1e-6));
  b.set("X", M_PI / 2);  // the nearest float32 lies just above π/2: large negative, finite
  b.step();
  CHECK(std::isfinite(b.get("Y")));
  CHECK(std::abs(b.get("Y")) > 1e6);
}
