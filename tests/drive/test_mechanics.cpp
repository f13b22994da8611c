// Mechanics and real loads against closed form and physics.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "blocks/drive/mechanics.hpp"
#include "blocks/drive/numerics.hpp"
#include "engine/registry.hpp"
#include "tests/drive/measure.hpp"
#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;
using fbc::testing::mean_period;

using fbc::testing::cycles;
using fbc::testing::kTa;

namespace {
// The harness's reset() restores the input defaults, so the initial state is set through S.
void set_state(BlockHarness& b) {
  b.set("S", 1);
  b.step();
  b.set("S", 0);
}
}  // namespace

TEST_CASE("MECH_RIGID coasts down as w0·exp(-B·t/J)", "[drive][mech]") {
  BlockHarness b("MECH_RIGID", kTa);
  const double j = 0.0112, bv = 0.01, w0 = 100;
  b.set("J", j);
  b.set("B", bv);
  b.set("OMEGA0", w0);
  set_state(b);
  CHECK(b.get("OMEGA") == w0);
  for (int s = 1; s <= 10; ++s) {
    b.step(cycles(0.5));
    const double t = 0.5 * s;
    // RK4 at 25 µs on a 1.1 s time constant: relative error far below 1e-9
    CHECK(b.get("OMEGA") == Approx(w0 * std::exp(-bv * t / j)).epsilon(1e-9));
    CHECK(b.get("PHI") == Approx(w0 * j / bv * (1 - std::exp(-bv * t / j))).epsilon(1e-9));
  }
  CHECK(b.get("FAULT") == 0);
}

TEST_CASE("MECH_RIGID takes more substeps the cycle its damping makes it stiff", "[drive][mech]") {
  BlockHarness b("MECH_RIGID", kTa);
  const double j = 0.0112, w0 = 100;
  b.set("J", j);
  b.set("B", 0.01);
  b.set("OMEGA0", w0);
  set_state(b);
  b.step(10);  // 5 substeps per cycle, counted once and kept
  const double w1 = b.get("OMEGA");
  CHECK(w1 == Approx(w0 * std::exp(-0.01 / j * 10 * kTa)).epsilon(1e-9));
  // B/J = 1e5 1/s: 25 substeps keep h·λ at 0.5 (RK4 within 1 % over the cycle); the 5 of
  // before would give 0.648^5 = 0.11 of w1 where e^(−12.5) = 3.7e-6 is right.
  b.set("B", 1e5 * j);
  b.step();
  CHECK(b.get("OMEGA") == Approx(w1 * std::exp(-1e5 * kTa)).epsilon(0.02));
}

TEST_CASE("MECH_RIGID with Coulomb friction stops at the closed-form instant and stays", "[drive][mech]") {
  BlockHarness b("MECH_RIGID", kTa);
  const double j = 0.0112, bv = 0.01, tc = 0.5, w0 = 50, k = bv / j, wc = tc / bv;
  b.set("J", j);
  b.set("B", bv);
  b.set("T_C", tc);
  b.set("T_S", 0.8);
  b.set("OMEGA0", w0);
  set_state(b);
  const double t_stop = std::log(1 + w0 / wc) / k;  // 0.776 s
  const double phi_stop = (w0 + wc) * (1 - std::exp(-k * t_stop)) / k - wc * t_stop;
  int n = 0;
  for (; (n + 1) * kTa < t_stop; ++n) {
    b.step();
    const double t = (n + 1) * kTa;
    REQUIRE(b.get("OMEGA") == Approx((w0 + wc) * std::exp(-k * t) - wc).margin(1e-9 * w0));
  }
  b.step(cycles(0.5));
  CHECK(b.get("OMEGA") == 0.0);
  CHECK(b.get("REST") == 1);
  CHECK(b.get("PHI") == Approx(phi_stop).margin(1e-9));
  const double phi = b.get("PHI");
  b.step(cycles(1.0));
  CHECK(b.get("PHI") == phi);  // at rest with no torque: no creep
}

TEST_CASE("MECH_RIGID breaks away exactly above the static friction torque", "[drive][mech]") {
  BlockHarness b("MECH_RIGID", kTa);
  const double j = 0.0112, bv = 0.01, tc = 1.2, ts = 1.5;
  b.set("J", j);
  b.set("B", bv);
  b.set("T_C", tc);
  b.set("T_S", ts);
  set_state(b);

  SECTION("forward") {
    b.set("T_M", ts - 0.01);
    b.step(cycles(1.0));
    CHECK(b.get("OMEGA") == 0.0);  // below breakaway: exactly at rest
    CHECK(b.get("PHI") == 0.0);
    CHECK(b.get("T_F") == Approx(-(ts - 0.01)));
    b.set("T_M", ts + 0.01);
    b.step(cycles(0.01));
    // moving: J·dω/dt = T − Tc − B·ω  ->  ω = ((T − Tc)/B)·(1 − e^(−B·t/J))
    const double w = (ts + 0.01 - tc) / bv * (1 - std::exp(-bv * 0.01 / j));
    CHECK(b.get("OMEGA") == Approx(w).epsilon(1e-9));
    // once moving, a torque between Tc and Ts keeps it moving
    b.set("T_M", 1.3);
    b.step(cycles(0.1));
    CHECK(b.get("OMEGA") > w);
    // torque removed: decelerates, stops and sticks (0 < Ts)
    b.set("T_M", 0);
    b.step(cycles(1.0));
    CHECK(b.get("OMEGA") == 0.0);
    CHECK(b.get("REST") == 1);
  }
  SECTION("backward, through the load torque") {
    b.set("T_M", 0.5);
    b.set("T_L", 0.5 + ts - 0.001);
    b.step(cycles(1.0));
    CHECK(b.get("OMEGA") == 0.0);
    b.set("T_L", 0.5 + ts + 0.001);
    b.step(cycles(0.1));
    CHECK(b.get("OMEGA") < 0.0);
    CHECK(b.get("OMEGA") == Approx(-(ts + 0.001 - tc) / bv * (1 - std::exp(-bv * 0.1 / j))).epsilon(1e-9));
  }
}

TEST_CASE("LOAD_FLYWHEEL step response is (T/B)·(1 − e^(−B·t/J))", "[drive][mech]") {
  BlockHarness b("LOAD_FLYWHEEL", kTa);
  const double j = 3 * 0.0112, bv = 0.03, t = 2.0, text = 0.5;
  b.set("J_EM", j);
  b.set("B_EM", bv);
  b.set("T_M", t);
  b.set("T_EXT", text);
  b.step(cycles(2.0));
  CHECK(b.get("OMEGA") == Approx((t - text) / bv * (1 - std::exp(-bv * 2.0 / j))).epsilon(1e-9));
  CHECK(b.get("ALPHA") == Approx((t - text - bv * b.get("OMEGA")) / j).epsilon(1e-4));
}

TEST_CASE("MECH_2MASS oscillates at sqrt(K·(J1+J2)/(J1·J2))", "[drive][mech]") {
  BlockHarness b("MECH_2MASS", kTa);
  const double j1 = 0.004, j2 = 0.0072, k = 500;
  b.set("J1", j1);
  b.set("J2", j2);
  b.set("B1", 0);
  b.set("B2", 0);
  b.set("K", k);
  const double w_res = std::sqrt(k * (j1 + j2) / (j1 * j2));  // 441 rad/s, 70 Hz
  const double t_m = 1.0;
  const double mean = t_m * j2 / (j1 + j2);  // clutch torque that accelerates side 2 with side 1

  auto measure = [&](double d) {
    b.set("D", d);
    set_state(b);
    b.set("T_M", t_m);
    std::vector<double> ts;
    for (int n = 0; n < cycles(0.3); ++n) {
      b.step();
      ts.push_back(b.get("T_SHAFT"));
      // no friction: total momentum J1·ω1 + J2·ω2 = T_M·t
      REQUIRE(j1 * b.get("OMEGA1") + j2 * b.get("OMEGA2") == Approx(t_m * (n + 1) * kTa).epsilon(1e-9));
    }
    return 2 * std::numbers::pi / mean_period(ts, kTa, mean);
  };

  SECTION("undamped") {
    const double w = measure(0);
    INFO("measured " << w << " rad/s, relative error " << (w - w_res) / w_res);
    CHECK(w == Approx(w_res).epsilon(1e-4));
  }
  SECTION("damped: w_res·sqrt(1 − zeta²)") {
    const double d = 0.1, zeta = d / (2 * std::sqrt(k * j1 * j2 / (j1 + j2)));
    const double w = measure(d);
    INFO("measured " << w << " rad/s, zeta " << zeta << ", relative error " << (w / (w_res * std::sqrt(1 - zeta * zeta)) - 1));
    CHECK(w == Approx(w_res * std::sqrt(1 - zeta * zeta)).epsilon(1e-4));
  }
}

TEST_CASE("LOAD_PENDULUM conserves energy without friction and swings at 2π·sqrt(J/(m·g·l))", "[drive][mech]") {
  BlockHarness b("LOAD_PENDULUM", kTa);
  b.set("M", 0.5);
  b.set("L", 0.21);
  b.set("R", 0.2424);
  set_state(b);
  const double j = 0.4 * 0.5 * 0.2424 * 0.2424 + 0.5 * 0.21 * 0.21;
  CHECK(b.get("J_EM") == Approx(j).epsilon(1e-12));
  CHECK(b.get("J_EM") == Approx(0.0338).epsilon(1e-3));  // the paper's value

  SECTION("energy over 10 s at 1 rad amplitude") {
    b.set("PHI0", 1.0);
    set_state(b);
    const double e0 = b.get("E");
    CHECK(e0 == Approx(0.5 * 9.81 * 0.21 * (1 - std::cos(1.0))).epsilon(1e-12));
    double worst = 0;
    for (int n = 0; n < cycles(10.0); ++n) {
      b.step();
      worst = std::max(worst, std::abs(b.get("E") - e0) / e0);
    }
    INFO("worst relative energy error " << worst);
    CHECK(worst < 1e-9);
  }
  SECTION("small-angle period") {
    b.set("PHI0", 0.01);  // amplitude correction θ²/16 = 6e-6
    set_state(b);
    std::vector<double> phi;
    for (int n = 0; n < cycles(10.0); ++n) {
      b.step();
      phi.push_back(b.get("PHI"));
    }
    const double period = mean_period(phi, kTa);
    const double expected = 2 * std::numbers::pi * std::sqrt(j / (0.5 * 9.81 * 0.21));
    INFO("period " << period << " s, relative error " << (period - expected) / expected);
    CHECK(period == Approx(expected).epsilon(1e-4));
  }
}

TEST_CASE("plant models never output NaN or INF and flag what they cannot model", "[drive][mech]") {
  SECTION("non-finite torque") {
    BlockHarness b("MECH_RIGID", kTa);
    b.set("T_M", std::numeric_limits<double>::quiet_NaN());
    b.step(10);
    CHECK(std::isfinite(b.get("OMEGA")));
    CHECK(b.get("FAULT") == 1);
  }
  SECTION("runaway speed is clamped") {
    BlockHarness b("LOAD_FLYWHEEL", kTa);
    b.set("J_EM", 1e-6);
    b.set("T_M", 1e3);
    b.set("W_MAX", 500);
    b.step(100);
    CHECK(b.get("OMEGA") == 500);
    CHECK(b.get("FAULT") == 1);
  }
  SECTION("a stiff clutch gets more substeps rather than diverging") {
    BlockHarness b("MECH_2MASS", 1e-3);
    b.set("K", 1e7);  // 40 000 rad/s with the default inertias: needs h < 12 µs
    b.set("T_M", 1.0);
    b.step(1000);
    CHECK(b.get("FAULT") == 0);
    CHECK(b.get("T_SHAFT") == Approx(0.5).epsilon(1e-2));  // half the torque drives side 2
  }
}

TEST_CASE("substeps: at least the requested, 25 µs and stable for the fastest mode", "[drive][mech]") {
  using fbc::drive::substeps;
  CHECK(substeps(0, 125e-6, 0) == 5);
  CHECK(substeps(0, 1e-3, 0) == 40);
  CHECK(substeps(8, 125e-6, 0) == 8);
  CHECK(substeps(0, 125e-6, 1e5) == 25);  // h·λ <= 0.5
  CHECK(substeps(0, 1.0, 1e9) == 0);      // beyond kMaxSubsteps: the model flags itself
}

TEST_CASE("a DUT swinging the pendulum: the drive's work equals the pendulum's energy gain", "[drive][mech]") {
  // The torque is held over each cycle, so the work of a cycle is exactly M_ACT·Δφ.
  BlockHarness dut("S120_INDUCTION", kTa);
  BlockHarness pend("LOAD_PENDULUM", kTa);
  pend.set("M", 1.5);
  dut.set("p1120", 0.5);
  dut.set("p1121", 0.5);
  const double e0 = pend.get("E");
  double work = 0;
  for (int n = 0; n < cycles(3.0); ++n) {
    dut.set("p1070", n < cycles(1.0) ? 60.0 : -30.0);  // up, then reversing: the swing changes direction
    dut.set("OMEGA", pend.get("OMEGA"));
    dut.set("PHI", pend.get("PHI"));
    dut.step();
    const double phi = pend.get("PHI");
    pend.set("T_M", dut.get("M_ACT"));
    pend.step();
    work += dut.get("M_ACT") * (pend.get("PHI") - phi);
  }
  const double gain = pend.get("E") - e0;
  INFO("work " << work << " J, energy gain " << gain << " J, relative difference " << (gain / work - 1));
  CHECK(std::abs(gain) > 0.1);  // the pendulum really swings
  CHECK(gain == Approx(work).epsilon(1e-8));
}

TEST_CASE("plant models flag a parameter outside the model, and stay finite", "[drive][mech]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* type;
    const char* pin;
    double value;
  };
  for (const Case& c : {Case{"MECH_RIGID", "J", 0}, Case{"MECH_RIGID", "J", -0.01}, Case{"MECH_RIGID", "J", 1e-12},
                        Case{"MECH_RIGID", "B", -0.01}, Case{"MECH_RIGID", "T_C", -1}, Case{"MECH_RIGID", "T_S", nan},
                        Case{"MECH_RIGID", "W_MAX", 0}, Case{"LOAD_FLYWHEEL", "J_EM", nan},
                        Case{"LOAD_FLYWHEEL", "B_EM", -1}, Case{"LOAD_PENDULUM", "M", -1.5},
                        Case{"LOAD_PENDULUM", "L", -0.2}, Case{"LOAD_PENDULUM", "G", nan},
                        Case{"LOAD_PENDULUM", "B_EM", -0.01}, Case{"MECH_2MASS", "J2", 0},
                        Case{"MECH_2MASS", "K", -1000}, Case{"MECH_2MASS", "D", -0.05},
                        Case{"MECH_2MASS", "B1", nan}}) {
    CAPTURE(c.type, c.pin, c.value);
    BlockHarness nominal(c.type, kTa), b(c.type, kTa);
    for (BlockHarness* h : {&nominal, &b}) h->set("T_M", 1.0);
    b.set(c.pin, c.value);
    nominal.step(100);
    b.step(100);
    CHECK(nominal.get("FAULT") == 0);
    CHECK(b.get("FAULT") == 1);
    for (const char* out : {"OMEGA", "OMEGA1", "OMEGA2"})
      if (fbc::BlockRegistry::global().find(c.type)->pin_index(out) >= 0) CHECK(std::isfinite(b.get(out)));
  }
}
