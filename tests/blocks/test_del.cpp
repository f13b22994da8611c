#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("DEL delays X by N cycles", "[blocks][DEL]") {
  BlockHarness b("DEL", 0.001);
  b.set("N", 3);
  for (int n = 0; n < 10; ++n) {
    b.set("X", n + 1);
    b.step();
    CHECK(b.get("Y") == (n >= 3 ? n - 2 : 0));  // before reset the inputs were 0
  }
  b.set("N", 0);
  b.set("X", 42);
  b.step();
  CHECK(b.get("Y") == 42);
}

TEST_CASE("DEL clamps N to 128 cycles", "[blocks][DEL]") {
  BlockHarness b("DEL", 0.001);
  b.set("N", 1000);
  b.set("X", 1.0);
  b.step(128);
  CHECK(b.get("Y") == 0.0);
  b.step();
  CHECK(b.get("Y") == 1.0);
}
