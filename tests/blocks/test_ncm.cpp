#include <catch2/catch.hpp>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("NCM compares in each type", "[blocks][NCM]") {
  for (const char* type : {"NCM", "NCM_I", "NCM_D"}) {
    INFO(type);
    BlockHarness b(type, 0.001);
    b.set("X1", 3);
    b.set("X2", 2);
    b.step();
    CHECK((b.get("QU") == 1 && b.get("QE") == 0 && b.get("QL") == 0));
    b.set("X2", 3);
    b.step();
    CHECK((b.get("QU") == 0 && b.get("QE") == 1 && b.get("QL") == 0));
    b.set("X2", 4);
    b.step();
    CHECK((b.get("QU") == 0 && b.get("QE") == 0 && b.get("QL") == 1));
  }
}

TEST_CASE("NCM compares float32 values, not the doubles written", "[blocks][NCM]") {
  BlockHarness b("NCM", 0.001);
  b.set("X1", 0.1);
  b.set("X2", 0.1000000001);  // the same float32
  b.step();
  CHECK(b.get("QE") == 1);
}
