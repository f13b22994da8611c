#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("I_D is exact and has no flag", "[blocks][I_D]") {
  BlockHarness b("I_D", 0.001);
  b.set("X", -32768);
  b.step();
  CHECK(b.get("Y") == -32768);
  CHECK(b.type().pin_index("QF") < 0);
}
