#include <catch2/catch.hpp>
#include <string>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

namespace {
// Y = X² sampled at A = -9.5, -8.5, ..., 9.5.
void square_table(BlockHarness& b) {
  for (int k = 1; k <= 20; ++k) {
    const double a = -10.5 + k;
    b.set("A" + std::to_string(k), a);
    b.set("B" + std::to_string(k), a * a);
  }
}
}  // namespace

TEST_CASE("PLI20 interpolates linearly between points", "[blocks][PLI20]") {
  BlockHarness b("PLI20", 0.001);
  square_table(b);
  b.set("X", 0.0);  // between -0.5 and 0.5: chord value 0.25
  b.step();
  CHECK(b.get("Y") == Approx(0.25).margin(1e-6));
  b.set("X", 2.5);  // on a point
  b.step();
  CHECK(b.get("Y") == Approx(6.25).margin(1e-6));
  b.set("X", 3.0);  // chord between (2.5, 6.25) and (3.5, 12.25)
  b.step();
  CHECK(b.get("Y") == Approx(9.25).margin(1e-5));
}

TEST_CASE("PLI20 holds the end values outside the points", "[blocks][PLI20]") {
  BlockHarness b("PLI20", 0.001);
  square_table(b);
  b.set("X", -100.0);
  b.step();
  CHECK(b.get("Y") == 90.25);
  b.set("X", 1e30);
  b.step();
  CHECK(b.get("Y") == 90.25);
}

TEST_CASE("PLI20 spans the whole REAL range without overflow", "[blocks][PLI20]") {
  BlockHarness b("PLI20", 0.001);
  for (int k = 1; k <= 20; ++k) {
    b.set("A" + std::to_string(k), k == 1 ? -3e38 : 3e38);
    b.set("B" + std::to_string(k), k == 1 ? 3e38 : -3e38);
  }
  b.set("X", 0.0);  // midway: Y = 0
  b.step();
  CHECK(b.get("Y") == Approx(0.0).margin(1e32));
  b.set("X", 1.5e38);
  b.step();
  CHECK(b.get("Y") == Approx(-1.5e38).epsilon(1e-5));
}
