#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("LIM limits X to [LL, LU] with QU / QL", "[blocks][LIM]") {
  BlockHarness b("LIM", 0.001);
  b.set("LU", 2.0);
  b.set("LL", -1.0);
  b.set("X", 0.5);
  b.step();
  CHECK(b.get("Y") == 0.5);
  CHECK((b.get("QU") == 0 && b.get("QL") == 0));
  b.set("X", 2.5);
  b.step();
  CHECK(b.get("Y") == 2.0);
  CHECK((b.get("QU") == 1 && b.get("QL") == 0));
  b.set("X", 2.0);  // at the limit counts as limited
  b.step();
  CHECK(b.get("QU") == 1);
  b.set("X", -3.0);
  b.step();
  CHECK(b.get("Y") == -1.0);
  CHECK((b.get("QU") == 0 && b.get("QL") == 1));
  b.set("LL", 5.0);  // LL >= LU: Y = LU, both flags
  b.step();
  CHECK(b.get("Y") == 2.0);
  CHECK((b.get("QU") == 1 && b.get("QL") == 1));
}

TEST_CASE("LIM_I and LIM_D limit integers, the defaults pass everything", "[blocks][LIM]") {
  BlockHarness i("LIM_I", 0.001);
  i.set("X", -32768);
  i.step();
  CHECK(i.get("Y") == -32768);
  i.set("LL", -100);
  i.step();
  CHECK(i.get("Y") == -100);
  CHECK(i.get("QL") == 1);

  BlockHarness d("LIM_D", 0.001);
  d.set("X", 123456789);
  d.set("LU", 100000);
  d.step();
  CHECK(d.get("Y") == 100000);
  CHECK(d.get("QU") == 1);
}
