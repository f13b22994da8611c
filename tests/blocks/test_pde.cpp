#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("PDE switches on T after I rises, off at once", "[blocks][PDE]") {
  BlockHarness b("PDE", 0.001);
  b.set("T", 0.01);  // 10 cycles
  b.set("I", 1);
  for (int n = 0; n < 10; ++n) {
    b.step();
    REQUIRE(b.get("Q") == 0);
  }
  b.step();  // 10 TA after the rising cycle
  CHECK(b.get("Q") == 1);
  b.set("I", 0);
  b.step();
  CHECK(b.get("Q") == 0);
  b.set("I", 1);  // an interruption restarts the delay
  b.step(5);
  b.set("I", 0);
  b.step();
  b.set("I", 1);
  b.step(10);
  CHECK(b.get("Q") == 0);
  b.step();
  CHECK(b.get("Q") == 1);
}

TEST_CASE("PDE: T = 0 passes I, T rounds up to whole cycles", "[blocks][PDE]") {
  BlockHarness b("PDE", 0.001);
  b.set("I", 1);
  b.step();
  CHECK(b.get("Q") == 1);
  b.set("I", 0);
  b.step();
  b.set("T", 0.0025);  // 3 cycles
  b.set("I", 1);
  b.step(3);
  CHECK(b.get("Q") == 0);
  b.step();
  CHECK(b.get("Q") == 1);
}
