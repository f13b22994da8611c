#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("LVM monitors M ± L with hysteresis HY inside the band", "[blocks][LVM]") {
  BlockHarness b("LVM", 0.001);
  b.set("M", 10.0);
  b.set("L", 2.0);
  b.set("HY", 0.5);
  struct Case { double x; int qu, qm, ql; };
  const Case cases[] = {{10, 0, 1, 0},   {12, 0, 1, 0},  {12.1, 1, 0, 0}, {11.6, 1, 0, 0}, {11.5, 0, 1, 0},
                        {12.0, 0, 1, 0}, {7.9, 0, 0, 1}, {8.4, 0, 0, 1},  {8.5, 0, 1, 0},  {8.0, 0, 1, 0}};
  for (const auto& c : cases) {
    b.set("X", c.x);
    b.step();
    INFO("X = " << c.x);
    CHECK(b.get("QU") == c.qu);
    CHECK(b.get("QM") == c.qm);
    CHECK(b.get("QL") == c.ql);
  }
}
