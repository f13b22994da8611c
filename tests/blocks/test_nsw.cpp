#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("NSW selects X0 or X1 in each type", "[blocks][NSW]") {
  for (const char* type : {"NSW", "NSW_I", "NSW_D"}) {
    INFO(type);
    BlockHarness b(type, 0.001);
    b.set("X0", -7);
    b.set("X1", 12);
    b.step();
    CHECK(b.get("Y") == -7);
    b.set("I", 1);
    b.step();
    CHECK(b.get("Y") == 12);
  }
  BlockHarness d("NSW_D", 0.001);
  d.set("X0", 2147483647);  // a DINT passes unchanged (no REAL on the way)
  d.step();
  CHECK(d.get("Y") == 2147483647);
}
