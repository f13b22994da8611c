#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("MIS selects the minimum, unused inputs never win", "[blocks][MIS]") {
  BlockHarness b("MIS", 0.001);
  b.set("X1", 5.0);
  b.set("X2", 7.0);
  b.step();
  CHECK(b.get("Y") == 5.0);
  b.set("X3", -0.5);
  b.step();
  CHECK(b.get("Y") == -0.5);

  BlockHarness i("MIS_I", 0.001);
  i.set("X2", 300);
  i.set("X4", 299);
  i.step();
  CHECK(i.get("Y") == 299);

  BlockHarness d("MIS_D", 0.001);
  d.set("X1", -100000);
  d.set("X4", 5);
  d.step();
  CHECK(d.get("Y") == -100000);
}
