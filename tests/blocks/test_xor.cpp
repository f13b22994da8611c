#include <catch2/catch.hpp>
#include <string>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("XOR is the parity of the inputs", "[blocks][XOR]") {
  BlockHarness b("XOR", 0.001);
  for (int m = 0; m < 16; ++m) {
    int ones = 0;
    for (int k = 0; k < 4; ++k) {
      b.set("I" + std::to_string(k + 1), (m >> k) & 1);
      ones += (m >> k) & 1;
    }
    b.step();
    INFO("inputs " << m);
    CHECK(b.get("Q") == ones % 2);
  }
}
