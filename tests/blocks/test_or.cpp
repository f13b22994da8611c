#include <catch2/catch.hpp>
#include <string>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("OR is 1 when any input is 1", "[blocks][OR]") {
  BlockHarness b("OR", 0.001);
  b.step();
  CHECK(b.get("Q") == 0);
  for (int k = 1; k <= 4; ++k) {
    const std::string pin = "I" + std::to_string(k);
    b.set(pin, 1);
    b.step();
    CHECK(b.get("Q") == 1);
    b.set(pin, 0);
    b.step();
    CHECK(b.get("Q") == 0);
  }
}
