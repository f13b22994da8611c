#include <catch2/catch.hpp>
#include <cmath>

#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("PROFILE: holds, ramps linearly, jumps and holds the last point", "[stimulus]") {
  BlockHarness b("PROFILE", 0.001);
  b.set("N", 4);
  b.set("T1", 0.010);
  b.set("Y1", 0);
  b.set("T2", 0.020);
  b.set("Y2", 100);
  b.set("T3", 0.030);
  b.set("Y3", 100);
  b.set("T4", 0.030);  // a jump at 30 ms
  b.set("Y4", -50);
  std::vector<double> y;
  for (int k = 0; k < 40; ++k) {
    b.step();
    y.push_back(b.get("Y"));
  }
  CHECK(y[5] == 0);                                   // t = 5 ms, before T1
  CHECK(y[15] == Approx(50).margin(1e-4));            // halfway up the ramp
  CHECK(y[20] == 100);                                // t = 20 ms, at point 2
  CHECK(y[29] == 100);                                // held
  CHECK(y[30] == -50);                                // jumped at 30 ms
  CHECK(y[39] == -50);                                // last point held
  CHECK(b.get("T") == Approx(0.039).margin(1e-12));
}

TEST_CASE("SINE: offset before T0, then the sinusoid", "[stimulus]") {
  BlockHarness b("SINE", 0.001);
  b.set("OFFS", 2);
  b.set("AMP", 3);
  b.set("F", 10);
  b.set("T0", 0.005);
  for (int k = 0; k < 100; ++k) {
    b.step();
    const double t = k * 0.001;
    const double want = t < 0.005 ? 2.0 : 2.0 + 3.0 * std::sin(2 * M_PI * 10 * (t - 0.005));
    REQUIRE(b.get("Y") == Approx(want).margin(1e-6));
  }
}
