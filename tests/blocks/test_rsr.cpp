#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("RSR stores S, reset dominates", "[blocks][RSR]") {
  BlockHarness b("RSR", 0.001);
  // S, R, expected Q
  const int seq[][3] = {{0, 0, 0}, {1, 0, 1}, {0, 0, 1}, {1, 1, 0}, {0, 0, 0}, {1, 0, 1}, {0, 1, 0}};
  for (const auto& c : seq) {
    b.set("S", c[0]);
    b.set("R", c[1]);
    b.step();
    CHECK(b.get("Q") == c[2]);
    CHECK(b.get("QN") == 1 - c[2]);
  }
}
