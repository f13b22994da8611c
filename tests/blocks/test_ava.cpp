#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("AVA gives |X| and the sign", "[blocks][AVA]") {
  BlockHarness b("AVA", 0.001);
  b.set("X", -2.5);
  b.step();
  CHECK(b.get("Y") == 2.5);
  CHECK(b.get("SN") == 1);
  b.set("X", 3.0);
  b.step();
  CHECK(b.get("Y") == 3.0);
  CHECK(b.get("SN") == 0);
}

TEST_CASE("AVA_I and AVA_D saturate |MIN| with QF", "[blocks][AVA]") {
  BlockHarness i("AVA_I", 0.001);
  i.set("X", -32768);
  i.step();
  CHECK(i.get("Y") == 32767);
  CHECK(i.get("SN") == 1);
  CHECK(i.get("QF") == 1);
  i.set("X", -32767);
  i.step();
  CHECK(i.get("Y") == 32767);
  CHECK(i.get("QF") == 0);

  BlockHarness d("AVA_D", 0.001);
  d.set("X", -2147483648.0);
  d.step();
  CHECK(d.get("Y") == 2147483647);
  CHECK(d.get("QF") == 1);
  d.set("X", -12);
  d.step();
  CHECK(d.get("Y") == 12);
  CHECK(d.get("QF") == 0);
}
