// Drive axes: speed control against the discrete closed form, torque limits,
// current-loop lag, ramp-function generator, torque estimate.
#include <catch2/catch.hpp>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "tests/drive/measure.hpp"
#include "tests/support/block_harness.hpp"

using fbc::testing::BlockHarness;

using fbc::testing::cycles;
using fbc::testing::kTa;
using fbc::testing::kTwoPi;

namespace {
double as_real(double v) { return static_cast<double>(static_cast<float>(v)); }  // a REAL pin holds float

// A drive on a rigid shaft, values copied across each 125 µs cycle in chart
// order: the drive reads the speed of the last cycle, the shaft integrates the
// drive's torque over the next.
struct Bench {
  BlockHarness drive;
  BlockHarness shaft{"MECH_RIGID", kTa};
  explicit Bench(const char* type) : drive(type, kTa) {}
  void step(int n = 1) {
    for (int k = 0; k < n; ++k) {
      drive.set("OMEGA", shaft.get("OMEGA"));
      drive.set("PHI", shaft.get("PHI"));
      drive.step();
      shaft.set("T_M", drive.get("M_ACT"));
      shaft.step();
    }
  }
};
}  // namespace

TEST_CASE("S120_INDUCTION speed step on a pure inertia matches the discrete closed form", "[drive][axis]") {
  // The speed controller every k-th current-controller cycle: p0115[1] = k·p0115[0].
  const int k_n = GENERATE(1, 2, 4);
  Bench b("S120_INDUCTION");
  const double j = 0.0112, kp = as_real(0.3), tn = as_real(0.021), t_iq = 500e-6;
  b.shaft.set("J", j);
  b.shaft.set("B", 0);
  b.drive.set("p1460", kp);
  b.drive.set("p1462", tn);
  b.drive.set("T_IQ", t_iq);
  b.drive.set("p0115_1", k_n * kTa);
  b.drive.set("p1120", 0);  // no ramp: a true step
  b.drive.set("p1121", 0);
  b.drive.set("p1520", 100);  // limits out of the way: the loop stays linear
  b.drive.set("p1521", -100);
  b.drive.set("M_MAX", 100);
  const double n_set = 100, w = n_set * kTwoPi / 60;
  b.drive.set("p1070", n_set);

  // Closed form at the current-controller cycle h = TA, state x(j) = [ω(j), YI, m(j−1), u(j−1)]:
  //   m(j) = a·m(j−1) + (1−a)·u(j−1)            current loop, one cycle dead time
  //   every k-th cycle (Ts = k·h, c = Ts/Tn):
  //     YI = YI + c·Kp·(w − ω(j)),  u(j) = Kp·(w − ω(j)) + YI
  //   otherwise u(j) = u(j−1)
  //   ω(j+1) = ω(j) + (h/J)·m(j)                pure inertia, torque held over h
  const double h = kTa, a = std::exp(-h / t_iq), c = k_n * h / tn;
  Eigen::Matrix4d speed, hold;
  speed << 1, 0, h * a / j, h * (1 - a) / j,  //
      -c * kp, 1, 0, 0,                       //
      0, 0, a, 1 - a,                         //
      -(1 + c) * kp, 1, 0, 0;
  hold << 1, 0, h * a / j, h * (1 - a) / j,  //
      0, 1, 0, 0,                            //
      0, 0, a, 1 - a,                        //
      0, 0, 0, 1;
  const Eigen::Vector4d in(0, c * kp, 0, (1 + c) * kp);
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  double worst = 0, peak = 0;
  for (int k = 0; k < cycles(1.0); ++k) {
    x = k % k_n == 0 ? Eigen::Vector4d(speed * x + in * w) : Eigen::Vector4d(hold * x);
    b.step();
    worst = std::max(worst, std::abs(b.shaft.get("OMEGA") - x[0]));
    peak = std::max(peak, x[0]);
  }
  INFO("k = " << k_n << ": worst deviation " << worst << " rad/s on a " << w
              << " rad/s step; closed-form overshoot " << (peak / w - 1) * 100 << " %");
  CHECK(worst < 1e-9 * w);
  CHECK(peak > 1.01 * w);                                  // the PI loop overshoots: the test sees dynamics
  CHECK(b.shaft.get("OMEGA") == Approx(w).epsilon(1e-3));  // integral action: no steady-state error
  CHECK(b.drive.get("r0063") == Approx(n_set).epsilon(1e-3));
}

TEST_CASE("the speed controller's period follows p0115_1 when it is changed during a run", "[drive][axis]") {
  Bench b("S120_INDUCTION");
  b.shaft.set("J", 0.0112);
  b.drive.set("p1120", 0);
  b.drive.set("p1070", 100);
  // The steps (of 125 µs) after which the PI output r1480 has changed: the speed controller ran.
  const auto runs = [&](int steps) {
    std::vector<int> at;
    for (int k = 0; k < steps; ++k) {
      const double before = b.drive.get("r1480");
      b.step();
      if (b.drive.get("r1480") != before) at.push_back(k);
    }
    return at;
  };
  const auto stride = [](const std::vector<int>& at) {
    std::vector<int> d;
    for (std::size_t k = 1; k < at.size(); ++k) d.push_back(at[k] - at[k - 1]);
    return d;
  };
  CHECK(runs(64).size() == 64);  // p0115_1 = p0115_0: every cycle
  b.drive.set("p0115_1", 4 * kTa);
  const auto slow = runs(64);
  CHECK(slow.size() == 16);
  CHECK(stride(slow) == std::vector<int>(15, 4));
  b.drive.set("p0115_1", 2 * kTa);
  const auto medium = runs(64);
  CHECK(medium.size() == 32);
  CHECK(stride(medium) == std::vector<int>(31, 2));
  b.drive.set("p0115_1", kTa);
  CHECK(runs(64).size() == 64);
}

TEST_CASE("a drive in a 1 ms group runs 8 current cycles per step and passes their mean torque", "[drive][axis]") {
  BlockHarness s("S120_SERVO", 1e-3);
  const double t_iq = 250e-6, a = std::exp(-kTa / t_iq);
  s.set("T_IQ", t_iq);
  s.set("p1503", 4);
  s.step();
  // current cycles j = 1..8: m(j) = 4·(1 − a^(j−1)); the setpoint enters at the first
  double mean = 0;
  for (int jj = 1; jj <= 8; ++jj) mean += 4 * (1 - std::pow(a, jj - 1)) / 8;
  CHECK(s.get("M_ACT") == Approx(mean).epsilon(1e-12));
  s.step();
  mean = 0;
  for (int jj = 9; jj <= 16; ++jj) mean += 4 * (1 - std::pow(a, jj - 1)) / 8;
  CHECK(s.get("M_ACT") == Approx(mean).epsilon(1e-12));
}

TEST_CASE("torque limits hold and the integrator does not wind up", "[drive][axis]") {
  Bench b("S120_INDUCTION");
  b.shaft.set("B", 0);
  b.drive.set("p1120", 0);
  b.drive.set("p1121", 0);
  const double lim = as_real(8), j = 0.0112, n_set = 1200, w = n_set * kTwoPi / 60;
  b.drive.set("p1070", n_set);
  double m_hi = 0, w_peak = 0, w_at = 0;
  bool seen_lim = false;
  for (int k = 0; k < cycles(0.5); ++k) {
    b.step();
    m_hi = std::max(m_hi, b.drive.get("M_ACT"));
    w_peak = std::max(w_peak, b.shaft.get("OMEGA"));
    if (k == cycles(0.05)) {
      seen_lim = b.drive.get("Q_LIM") == 1 && b.drive.get("r0079") == lim;
      w_at = b.shaft.get("OMEGA");
    }
  }
  CHECK(seen_lim);
  CHECK(m_hi <= lim);
  CHECK(m_hi == Approx(lim).epsilon(1e-9));
  // at the limit the shaft accelerates at lim/J (lag and dead time cost under a millisecond)
  CHECK(w_at == Approx(lim / j * 0.05).epsilon(0.02));
  INFO("overshoot after 0.16 s at the limit " << (w_peak / w - 1) * 100 << " %");
  // Holding the integrator gives 7.3 %; an integrator only clamped at the limits gives 10.0 %,
  // the linear loop (no limit) 40 %.
  CHECK(w_peak < 1.085 * w);
  // reversal: the lower limit holds
  b.drive.set("p1070", -n_set);
  double m_lo = 0;
  for (int k = 0; k < cycles(1.0); ++k) {
    b.step();
    m_lo = std::min(m_lo, b.drive.get("M_ACT"));
  }
  CHECK(m_lo >= -lim);
  CHECK(m_lo == Approx(-lim).epsilon(1e-9));
  CHECK(b.shaft.get("OMEGA") == Approx(-w).epsilon(1e-3));
}

TEST_CASE("S120_SERVO torque control: lag with one cycle of dead time, limits p1520/p1521 and M_MAX",
          "[drive][axis]") {
  BlockHarness s("S120_SERVO", kTa);
  const double t_iq = 250e-6, a = std::exp(-kTa / t_iq);
  s.set("T_IQ", t_iq);
  s.set("p1503", 5);
  s.set("p1511", 1);
  for (int k = 1; k <= 20; ++k) {
    s.step();
    REQUIRE(s.get("M_ACT") == Approx(6 * (1 - std::pow(a, k - 1))).margin(1e-12));
  }
  s.set("p1503", 20);
  double hi = 0;
  for (int k = 0; k < 200; ++k) {
    s.step();
    hi = std::max(hi, s.get("M_ACT"));
  }
  CHECK(hi <= as_real(7.3));
  CHECK(s.get("M_ACT") == Approx(as_real(7.3)).epsilon(1e-9));
  CHECK(s.get("Q_LIM") == 1);
  s.set("p1503", -30);
  s.step(200);
  CHECK(s.get("M_ACT") == Approx(as_real(-7.3)).epsilon(1e-9));
  s.set("p1521", -50);  // beyond what the motor can: M_MAX clamps
  s.set("M_MAX", 12);
  s.step(200);
  CHECK(s.get("r1539") == -12);
  CHECK(s.get("M_ACT") == Approx(-12).epsilon(1e-9));
  s.set("ON", 0);  // pulse inhibit: no torque at once
  s.step();
  CHECK(s.get("M_ACT") == 0);
}

TEST_CASE("the ramp-function generator ramps at p1082/p1120 up and p1082/p1121 down", "[drive][axis]") {
  BlockHarness d("S120_INDUCTION", kTa);
  d.set("p1082", 1500);
  d.set("p1120", 1.25);  // 1200 rpm/s
  d.set("p1121", 2.5);   // 600 rpm/s
  d.set("p1070", 1200);
  d.step(cycles(0.5));
  CHECK(d.get("r1150") == Approx(600).margin(1e-3));
  d.step(cycles(0.5));
  CHECK(d.get("r1150") == Approx(1200).margin(1e-3));
  d.set("p1070", -600);  // down to 0 at 600 rpm/s (2 s), then up to -600 at 1200 rpm/s (0.5 s)
  d.step(cycles(1.0));
  CHECK(d.get("r1150") == Approx(600).margin(1e-2));
  d.step(cycles(1.25));
  CHECK(d.get("r1150") == Approx(-300).margin(1e-2));
  d.step(cycles(0.5));
  CHECK(d.get("r1150") == Approx(-600).margin(1e-3));
  d.set("p1070", 5000);  // limited to p1082
  d.step(cycles(3.0));
  CHECK(d.get("r1150") == Approx(1500).margin(1e-3));
}

TEST_CASE("the torque estimate r0080 follows the actual torque within its configured error", "[drive][axis]") {
  BlockHarness d("S120_INDUCTION", kTa);
  d.set("p1300", 23);  // torque control: the setpoint shapes the torque directly
  const double g = 0.05, off = 0.2, t_est = 0.002;
  d.set("EST_GAIN", g);
  d.set("EST_OFFS", off);
  d.set("T_R0080", t_est);
  SECTION("steady torque: gain and offset error exactly") {
    d.set("p1503", 4);
    d.step(cycles(0.1));
    CHECK(d.get("r0080") == Approx((1 + g) * 4 + off).epsilon(1e-6));
    CHECK(std::abs(d.get("r0080") - d.get("M_ACT")) <= g * 4 + off + 1e-6);
  }
  SECTION("ramping torque: the smoothing adds a lag of rate·T") {
    const double rate = 16;  // N·m/s: 0 to 8 N·m in 0.5 s
    double worst = 0;
    for (int k = 1; k <= cycles(0.5); ++k) {
      d.set("p1503", rate * k * kTa);
      d.step();
      if (k * kTa > 10 * t_est)
        worst = std::max(worst, std::abs(d.get("r0080") - ((1 + g) * d.get("M_ACT") + off)));
    }
    INFO("worst deviation from (1+g)·m + offset " << worst << " N·m, bound " << (1 + g) * rate * t_est);
    CHECK(worst <= (1 + g) * rate * t_est * 1.01);
    CHECK(worst >= (1 + g) * rate * t_est * 0.9);  // the lag is really there
  }
  SECTION("no error configured: the estimate is the torque") {
    d.set("EST_GAIN", 0);
    d.set("EST_OFFS", 0);
    d.set("p1503", -3);
    d.step(cycles(0.1));
    CHECK(d.get("r0080") == Approx(-3).epsilon(1e-6));
  }
}

TEST_CASE("a drive with an encoder measures quantised speed, non-finite inputs are flagged", "[drive][axis]") {
  Bench b("S120_SERVO");
  b.drive.set("p1300", 21);
  b.drive.set("p0408", 2048);
  b.drive.set("p0418", 11);  // sin/cos encoder, 2^22 counts per revolution
  b.drive.set("p1441", 0.0005);
  b.drive.set("p1070", 300);
  b.step(cycles(0.5));
  const double quantum = kTwoPi / (2048.0 * 2048.0 * kTa) * 60 / kTwoPi;  // rpm per count per sample
  const double r0061 = b.drive.get("r0061");
  CHECK(std::abs(r0061 / quantum - std::round(r0061 / quantum)) < 1e-3);
  CHECK(b.drive.get("r0063") == Approx(300).margin(0.5));
  CHECK(b.drive.get("FAULT") == 0);
  b.drive.set("OMEGA", std::nan(""));
  b.drive.step();
  CHECK(b.drive.get("FAULT") == 1);
  CHECK(std::isfinite(b.drive.get("M_ACT")));
}
