#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("D_I saturates at the INT range with QF", "[blocks][D_I]") {
  BlockHarness b("D_I", 0.001);
  const double cases[][3] = {{40000, 32767, 1}, {-40000, -32768, 1}, {32767, 32767, 0}, {-32768, -32768, 0}, {5, 5, 0}};
  for (const auto& c : cases) {
    b.set("X", c[0]);
    b.step();
    INFO("X = " << c[0]);
    CHECK(b.get("Y") == c[1]);
    CHECK(b.get("QF") == c[2]);
  }
}
