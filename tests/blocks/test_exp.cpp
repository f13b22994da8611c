#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("EXP in float32, saturating beyond the REAL range", "[blocks][EXP]") {
  BlockHarness b("EXP", 0.001);
  b.step();
  CHECK(b.get("Y") == 1.0);
  b.set("X", 1.0);
  b.step();
  CHECK(b.get("Y") == Approx(M_E).epsilon(1e-7));
  b.set("X", 100.0);  // e^100 > 3.4e38
  b.step();
  CHECK(b.get("Y") == Approx(3.4028234663852886e38));
  b.set("X", -200.0);
  b.step();
  CHECK(b.get("Y") == 0.0);
}
