#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("MAS selects the maximum, unused inputs never win", "[blocks][MAS]") {
  BlockHarness b("MAS", 0.001);
  b.set("X1", -5.0);
  b.set("X2", -7.0);
  b.step();
  CHECK(b.get("Y") == -5.0);
  b.set("X4", 1.25);
  b.step();
  CHECK(b.get("Y") == 1.25);

  BlockHarness i("MAS_I", 0.001);
  i.set("X1", -300);
  i.set("X3", -200);
  i.step();
  CHECK(i.get("Y") == -200);

  BlockHarness d("MAS_D", 0.001);
  d.set("X2", 100000);
  d.set("X3", 100001);
  d.step();
  CHECK(d.get("Y") == 100001);
}
