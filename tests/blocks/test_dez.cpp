#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("DEZ: zero inside ±TH, shifted by TH outside", "[blocks][DEZ]") {
  BlockHarness b("DEZ", 0.001);
  b.set("TH", 0.5);
  const double cases[][2] = {{0.0, 0.0}, {0.5, 0.0}, {-0.5, 0.0}, {0.3, 0.0}, {2.0, 1.5}, {-2.0, -1.5}, {0.75, 0.25}};
  for (const auto& c : cases) {
    b.set("X", c[0]);
    b.step();
    INFO("X = " << c[0]);
    CHECK(b.get("Y") == c[1]);
  }
  b.set("TH", -1.0);  // a negative threshold counts as 0
  b.set("X", 0.1);
  b.step();
  CHECK(b.get("Y") == Approx(0.1));
}
