#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("NOT inverts", "[blocks][NOT]") {
  BlockHarness b("NOT", 0.001);
  b.step();
  CHECK(b.get("Q") == 1);
  b.set("I", 1);
  b.step();
  CHECK(b.get("Q") == 0);
}
