#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("SQR: square root, 0 for a negative input", "[blocks][SQR]") {
  BlockHarness b("SQR", 0.001);
  b.set("X", 2.25);
  b.step();
  CHECK(b.get("Y") == 1.5);
  b.set("X", 2.0);
  b.step();
  CHECK(b.get("Y") == static_cast<double>(std::sqrt(2.0f)));  // the float32 root
  b.set("X", -4.0);
  b.step();
  CHECK(b.get("Y") == 0.0);
  b.set("X", 3.4e38);
  b.step();
  CHECK(b.get("Y") == Approx(std::sqrt(3.4e38)).epsilon(1e-6));
}
