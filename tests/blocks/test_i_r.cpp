#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("I_R is exact", "[blocks][I_R]") {
  BlockHarness b("I_R", 0.001);
  for (double x : {-32768.0, -1.0, 0.0, 32767.0}) {
    b.set("X", x);
    b.step();
    CHECK(b.get("Y") == x);
  }
}
