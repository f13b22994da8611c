#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("BSW selects I0 or I1", "[blocks][BSW]") {
  BlockHarness b("BSW", 0.001);
  b.set("I0", 1);
  b.step();
  CHECK(b.get("Q") == 1);
  b.set("I", 1);
  b.step();
  CHECK(b.get("Q") == 0);
  b.set("I1", 1);
  b.set("I0", 0);
  b.step();
  CHECK(b.get("Q") == 1);
}
