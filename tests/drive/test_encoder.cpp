// Encoder quantisation and speed measurement.
#include <catch2/catch.hpp>
#include <cmath>

#include "tests/drive/measure.hpp"
#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

using fbc::testing::kTa;
using fbc::testing::kTwoPi;

TEST_CASE("ENCODER quantises the angle to p0408·2^p0418 counts per revolution", "[drive][encoder]") {
  BlockHarness b("ENCODER", kTa);
  b.set("p0408", 2048);
  b.set("p0418", 2);
  b.set("p1441", 0.01);
  const double cpr = 8192, step = kTwoPi / cpr;
  const double quantum = step / kTa;  // 6.14 rad/s: one count per sample
  const double w = 10.3;
  double sum_raw = 0;
  int n = 0;
  for (int k = 1; k <= 8000; ++k) {  // 1 s
    const double phi = w * k * kTa;
    b.set("PHI", phi);
    b.step();
    REQUIRE(b.get("POS") <= phi);
    REQUIRE(phi - b.get("POS") < step);
    REQUIRE(b.get("COUNT") == std::floor(phi / step));
    const double raw = b.get("OMEGA_RAW");
    REQUIRE(std::abs(raw / quantum - std::round(raw / quantum)) < 1e-9);  // whole counts per sample
    REQUIRE(std::abs(raw - w) < quantum);
    sum_raw += raw;
    ++n;
  }
  // the count differences telescope: their mean is the true speed within one count over the whole run
  CHECK(std::abs(sum_raw / n - w) <= quantum / n);
  // 10 ms smoothing over 80 samples takes the quantisation ripple down well below one quantum
  INFO("smoothed error " << b.get("OMEGA") - w << " rad/s, quantum " << quantum);
  CHECK(std::abs(b.get("OMEGA") - w) < 0.2 * quantum);
  CHECK(b.get("N") == Approx(b.get("OMEGA") * 60 / kTwoPi).epsilon(1e-6));
  CHECK(b.get("FAULT") == 0);
}

TEST_CASE("ENCODER with p0408 = 0 measures the ideal speed, and flags a non-finite angle", "[drive][encoder]") {
  BlockHarness b("ENCODER", kTa);
  b.set("p0408", 0);
  b.set("p1441", 0);
  for (int k = 1; k <= 100; ++k) {
    b.set("PHI", 3.7 * k * kTa);
    b.step();
  }
  CHECK(b.get("OMEGA") == Approx(3.7).epsilon(1e-9));
  CHECK(b.get("POS") == Approx(3.7 * 100 * kTa).epsilon(1e-12));
  b.set("PHI", std::nan(""));
  b.step();
  CHECK(b.get("FAULT") == 1);
  CHECK(std::isfinite(b.get("OMEGA")));
}
