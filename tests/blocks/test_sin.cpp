#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("SIN in radians, float32", "[blocks][SIN]") {
  BlockHarness b("SIN", 0.001);
  b.set("X", M_PI / 6);
  b.step();
  CHECK(b.get("Y") == Approx(0.5).margin(1e-7));
  b.set("X", -M_PI / 2);
  b.step();
  CHECK(b.get("Y") == Approx(-1.0).margin(1e-7));
  b.set("X", 1.0);
  b.step();
  CHECK(b.get("Y") == static_cast<double>(std::sin(1.0f)));
}
