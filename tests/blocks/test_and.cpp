#include <catch2/catch.hpp>
#include <string>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

namespace {
// Q of a gate for the input pattern given by the low four bits of m.
double gate(BlockHarness& b, int m) {
  for (int k = 0; k < 4; ++k) b.set("I" + std::to_string(k + 1), (m >> k) & 1);
  b.step();
  return b.get("Q");
}
}  // namespace

TEST_CASE("AND is 1 only when all four inputs are 1, unused inputs are 1", "[blocks][AND]") {
  BlockHarness b("AND", 0.001);
  b.set("I1", 1);
  b.step();
  CHECK(b.get("Q") == 1);  // I2..I4 at their default 1
  for (int m = 0; m < 16; ++m) {
    INFO("inputs " << m);
    CHECK(gate(b, m) == (m == 15 ? 1 : 0));
  }
}
