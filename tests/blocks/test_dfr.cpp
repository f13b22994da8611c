#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("DFR takes D on a rising edge of I only, R over S over the clock", "[blocks][DFR]") {
  BlockHarness b("DFR", 0.001);
  // I, D, S, R, expected Q
  const int seq[][5] = {{0, 1, 0, 0, 0},  // no edge
                        {1, 1, 0, 0, 1},  // edge: Q = D
                        {1, 0, 0, 0, 1},  // I stays 1: no edge
                        {0, 0, 0, 0, 1},
                        {1, 0, 0, 0, 0},  // edge: Q = D = 0
                        {0, 0, 1, 0, 1},  // S
                        {1, 0, 1, 0, 1},  // S wins over the clock
                        {0, 0, 1, 1, 0},  // R wins over S
                        {1, 1, 0, 1, 0}}; // R wins over the clock
  for (const auto& c : seq) {
    b.set("I", c[0]);
    b.set("D", c[1]);
    b.set("S", c[2]);
    b.set("R", c[3]);
    b.step();
    CHECK(b.get("Q") == c[4]);
    CHECK(b.get("QN") == 1 - c[4]);
  }
}
