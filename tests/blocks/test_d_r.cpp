#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("D_R rounds to the nearest float32", "[blocks][D_R]") {
  BlockHarness b("D_R", 0.001);
  b.set("X", 16777216);
  b.step();
  CHECK(b.get("Y") == 16777216.0);
  b.set("X", 16777217);  // not a float32
  b.step();
  CHECK(b.get("Y") == 16777216.0);
  b.set("X", 2147483647);
  b.step();
  CHECK(b.get("Y") == 2147483648.0);
}
