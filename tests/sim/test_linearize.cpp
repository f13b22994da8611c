// fbchart linearize: poles and frequency responses of the linearised chart,
// against closed forms (PT1 chains) and against an independent double-precision
// model of the ideal DEML bench (the chart's equations written out by hand).
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <numbers>

#include "engine/compiler.hpp"
#include "engine/context.hpp"
#include "runtime/sim/linearize.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

namespace {

using Cd = std::complex<double>;

std::shared_ptr<const CompiledChart> ideal_bench(const std::vector<std::string>& set) {
  CompileOptions o;
  for (const auto& s : set) {
    const auto eq = s.find('=');
    o.overrides[s.substr(0, eq)] = s.substr(eq + 1);
  }
  Diagnostics d;
  auto c = compile_file(source_dir() + "/charts/experiments/ideal_bench.xml", o, d);
  INFO(diag_text(d));
  REQUIRE(c);
  return c;
}

LinearModel must_linearize(const std::shared_ptr<const CompiledChart>& c, const LinearizeOptions& o) {
  std::string why;
  auto m = linearize(c, o, &why);
  INFO(why);
  REQUIRE(m);
  return *m;
}

std::vector<Pole> nonzero_poles(const LinearModel& m) {
  std::vector<Pole> ps;
  for (const Pole& p : poles(m))
    if (std::abs(p.z) > 1e-3) ps.push_back(p);
  return ps;
}

// The ideal bench at Ts = 125 µs written out in double: group 1 (DUT PI speed
// controller, bench integrator), then group 2 (the DEML chart with its linear
// load), each value as the blocks compute it, with the one-tick delays the run
// sequence gives (the bench reads Tl* and its speed of the previous tick, the
// load its friction of the previous tick). Around a steady state with nothing
// at a limit, so the map is affine; A and B are its exact differences.
struct BenchModel {
  double ta = 125e-6, kp = 0.3, tn = 0.021, jm = 0.0112, bm = 0.01;
  double jm_hat = 0.0112, bm_hat = 0.01, k = 50, h = 1.3, jem = 0.0112, bem = 0.01;

  // x = [i_part, ωr, ωr of the previous tick, ωem, ωem of the previous tick, ∫e, Tl*]
  Eigen::VectorXd step(const Eigen::VectorXd& x, double text) const {
    double i = x[0], wr = x[1], wr_prev = x[2], wem = x[3], wem_prev = x[4], inte = x[5];
    const double tl_prev = x[6];
    const double p = kp * (0 - wr_prev);  // the reference is constant: it drops out
    i += ta / tn * p;
    const double tm = p + i;
    wr += ta * (tm - tl_prev - bm * wr_prev) / jm;
    wr_prev = wr;
    const double accel_em = (tm - bem * wem_prev - text) / jem;
    wem += ta * accel_em;
    wem_prev = wem;
    const double e = wem - wr;
    inte += ta * e;
    const double tl = tm - (jm_hat * accel_em + bm_hat * wem + (h + jm_hat * k) * e + k * (bm_hat + h) * inte);
    Eigen::VectorXd y(7);
    y << i, wr, wr_prev, wem, wem_prev, inte, tl;
    return y;
  }
  Eigen::MatrixXd a() const {
    Eigen::MatrixXd m(7, 7);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(7);
    for (int j = 0; j < 7; ++j) m.col(j) = step(Eigen::VectorXd::Unit(7, j), 0) - step(zero, 0);
    return m;
  }
  Eigen::VectorXd b() const { return step(Eigen::VectorXd::Zero(7), 1) - step(Eigen::VectorXd::Zero(7), 0); }
  // ωr/ωem driven by Text at ω (rad/s)
  Cd ratio(double omega) const {
    const Cd z = std::exp(Cd(0, omega * ta));
    const Eigen::MatrixXcd lhs = z * Eigen::MatrixXcd::Identity(7, 7) - a().cast<Cd>();
    const Eigen::VectorXcd x = lhs.partialPivLu().solve(b().cast<Cd>());
    return x[1] / x[3];
  }
};

}  // namespace

TEST_CASE("linearize: two PT1 in series have their poles 1 - TA/T and the closed-form response", "[linearize]") {
  const auto c = must_compile(R"(
<chart name="pt1s" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/><group number="2" sampling="2ms"/></runtimeGroups>
  <parameters><param name="u" value="3"/></parameters>
  <blocks>
    <block type="PT1" name="a" group="1"><pin name="X" param="u"/><pin name="T" value="10ms"/></block>
    <block type="PT1" name="b" group="2"><pin name="X" from="a.Y"/><pin name="T" value="5ms"/></block>
  </blocks>
</chart>)");
  LinearizeOptions o;
  o.at_ns = 50'000'000;
  o.inputs = {"u"};
  o.outputs = {"b.Y"};
  const LinearModel m = must_linearize(c, o);
  CHECK(m.period_ticks == 2);  // the 2 ms group: the model steps over 2 ms
  const auto ps = nonzero_poles(m);
  REQUIRE(ps.size() == 2);
  // a runs twice per period: (1 - 1/10)²; b once at TA = 2 ms: 1 - 2/5.
  CHECK(ps[0].z.real() == Approx(0.81).margin(1e-5));
  CHECK(ps[1].z.real() == Approx(0.6).margin(1e-5));
  CHECK(ps[0].s.real() == Approx(std::log(0.81) / 2e-3).epsilon(1e-4));
  // Over one period a runs at the first and second tick, b at the first, after a:
  // a(k+1) = 0.81·a + 0.19·u, b(k+1) = 0.6·b + 0.4·(0.9·a + 0.1·u); both have gain 1.
  CHECK(std::abs(frequency_response(m, 0, 0, 1e-6)) == Approx(1).epsilon(1e-4));
  const double w = 2 * std::numbers::pi * 20;
  const Cd z = std::exp(Cd(0, w * 2e-3));
  const Cd a_of_u = 0.19 / (z - 0.81);
  const Cd b_of_u = 0.4 * (0.9 * a_of_u + 0.1) / (z - 0.6);
  const Cd h = frequency_response(m, 0, 0, w);
  CHECK(std::abs(h) == Approx(std::abs(b_of_u)).epsilon(1e-4));
  CHECK(std::arg(h) == Approx(std::arg(b_of_u)).margin(1e-4));
}

TEST_CASE("linearize: a positive feedback integrator is one pole outside the unit circle", "[linearize]") {
  const auto c = must_compile(R"(
<chart name="runaway" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="MUL" name="g"><pin name="X1" from="i.Y" feedback="true"/><pin name="X2" value="20"/></block>
    <block type="INT" name="i"><pin name="X" from="g.Y"/><pin name="TI" value="1s"/><pin name="S" value="0"/></block>
  </blocks>
</chart>)");
  const LinearModel m = must_linearize(c, {});
  const auto ps = nonzero_poles(m);
  REQUIRE(!ps.empty());
  // g reads i's output of the tick before, which is i's state: i(k+1) = (1 + TA·20/TI)·i(k)
  CHECK(std::abs(ps[0].z) == Approx(1.02).epsilon(1e-6));
  CHECK(std::abs(ps[0].z) > 1);
}

TEST_CASE("linearize: a common period beyond 64 bits is refused, not wrapped to a negative period", "[linearize]") {
  // Three groups of about 2^31 ticks each, pairwise coprime: their period, near 2^93 ticks, wraps
  // around in 64-bit arithmetic.
  const auto c = must_compile(R"(
<chart name="huge" baseClock="1ns">
  <runtimeGroups>
    <group number="1" sampling="2147483647ns"/><group number="2" sampling="2147483629ns"/>
    <group number="3" sampling="2147483587ns"/>
  </runtimeGroups>
  <blocks>
    <block type="PT1" name="a" group="1"><pin name="X" value="1"/><pin name="T" value="10s"/></block>
    <block type="PT1" name="b" group="2"><pin name="X" from="a.Y"/><pin name="T" value="10s"/></block>
    <block type="PT1" name="c" group="3"><pin name="X" from="b.Y"/><pin name="T" value="10s"/></block>
  </blocks>
</chart>)");
  std::string why;
  CHECK_FALSE(linearize(c, {}, &why));
  CHECK_THAT(why, Catch::Contains("common period of more than 10000000 ticks"));
}

TEST_CASE("linearize the ideal DEML bench, Jm = Ĵm: the roots are −k and −(B̂m + h)/Jm", "[linearize][deml]") {
  const auto c = ideal_bench({"Ts=125us"});
  LinearizeOptions o;
  o.at_ns = 2'000'000'000;  // 2 s: ramp done, Text on, nothing at a limit
  const LinearModel m = must_linearize(c, o);
  CHECK(m.kinks.empty());
  const BenchModel ref;
  const Eigen::EigenSolver<Eigen::MatrixXd> es(ref.a());
  std::vector<double> real_roots;  // of the independent model, continuous equivalents
  for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) {
    const Cd z = es.eigenvalues()[k];
    if (std::abs(z) > 1e-3 && z.imag() == 0) real_roots.push_back(std::log(z.real()) / ref.ta);
  }
  REQUIRE(real_roots.size() == 2);
  auto has_root = [&](double s, double tol) {
    for (const Pole& p : nonzero_poles(m))
      if (std::abs(p.s.imag()) < 1e-9 && std::abs(p.s.real() - s) <= tol) return true;
    return false;
  };
  for (double s : real_roots) {
    INFO("root of the independent discrete model " << s);
    CHECK(has_root(s, 0.05));  // rad/s: the float chart against the double model
  }
  // The continuous roots, shifted by sampling and the one-tick delay of Tl* at 125 µs by under 2.5 %.
  const double k = 50, w2 = (0.01 + 1.3) / 0.0112;
  CHECK(has_root(-k, 0.01 * k));
  CHECK(has_root(-w2, 0.025 * w2));
}

TEST_CASE("linearize the mismatched bench (Jm = 1.3·Ĵm, Bm = 2·B̂m): ωr/ωem against F1", "[linearize][deml]") {
  const auto c = ideal_bench({"Ts=125us", "Jm=0.01456", "Bm=0.02"});
  LinearizeOptions o;
  o.at_ns = 2'000'000'000;
  o.inputs = {"Text_amp"};
  o.outputs = {"omega_r", "omega_em"};
  const LinearModel m = must_linearize(c, o);
  BenchModel ref;
  ref.jm = 0.01456;
  ref.bm = 0.02;
  const F1Params f1{0.01456, 0.02, 0.0112, 0.01, 50, 1.3};
  for (double f : {1.0, 5.0, 10.0, 20.0, 50.0}) {
    const double w = 2 * std::numbers::pi * f;
    const Cd h = frequency_response(m, 0, 0, w) / frequency_response(m, 1, 0, w);
    const Cd d = ref.ratio(w), a = deml_f1(f1, Cd(0, w));
    INFO(f << " Hz: linearized " << h << ", discrete model " << d << ", F1 " << a);
    CHECK(std::abs(h / d - 1.0) < 2e-3);  // the chart against the independent discrete model
    // against the continuous F1: sampling at 125 µs and the one-tick delay of Tl* cost up to ω·T of phase
    // and ~1.5 % of gain at 50 Hz
    CHECK(std::abs(std::abs(h) / std::abs(a) - 1) < (f <= 10 ? 3e-3 : 1.6e-2));
    CHECK(std::abs(std::arg(h / a)) < (f <= 10 ? 1e-3 : w * ref.ta));
  }
  // F1 ≠ 1 here: the response is not trivially 1
  CHECK(std::abs(deml_f1(f1, Cd(0, 2 * std::numbers::pi * 20))) < 0.95);
}

TEST_CASE("Context snapshot and restore: a run from a snapshot is bit-identical", "[engine][linearize]") {
  const auto c = ideal_bench({});
  Context ctx(c);
  ctx.run_ticks(4000);
  const Context::Snapshot s = ctx.snapshot();
  ctx.run_ticks(1000);
  const auto w = c->find_signal("omega_r");
  REQUIRE(w);
  const double first = ctx.read(w->slot);
  ctx.restore(s);
  CHECK(ctx.tick() == 4000);
  ctx.run_ticks(1000);
  CHECK(ctx.read(w->slot) == first);
}

TEST_CASE("fbchart linearize: CLI report, and errors naming what is wrong", "[linearize][cli]") {
  const auto ok = run_fbchart(
      "linearize charts/experiments/ideal_bench.xml --set Ts=125us --at 2s --input Text_amp --output omega_r "
      "--ref omega_em --f1 --freq 10Hz");
  INFO(ok.out << ok.err);
  // The chart's time base is an integrator nothing closes a loop around: |z| = 0.999999, marginal, not stable.
  REQUIRE(ok.exit_code == 3);
  CHECK(ok.out.find("MARGINAL: 1 pole(s) on the unit circle") != std::string::npos);
  CHECK(ok.out.find("free integrator (time[y])") != std::string::npos);
  CHECK(ok.out.find("stable: every pole") == std::string::npos);
  CHECK(ok.out.find("omega_r/omega_em (driven by Text_amp)") != std::string::npos);
  CHECK(ok.out.find("-49.6") != std::string::npos);

  const auto bad = run_fbchart("linearize charts/experiments/ideal_bench.xml --input Text_ampl --output omega_r");
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("input 'Text_ampl' is neither a parameter nor an interface input") != std::string::npos);
  CHECK(bad.err.find("Text_amp") != std::string::npos);

  const auto structural = run_fbchart("linearize charts/experiments/ideal_bench.xml --input Ts --output omega_r");
  CHECK(structural.exit_code == 2);
  CHECK(structural.err.find("sets a sampling time") != std::string::npos);

  const auto nyquist =
      run_fbchart("linearize charts/experiments/ideal_bench.xml --input Text_amp --output omega_r --freq 900Hz");
  CHECK(nyquist.exit_code == 2);
  CHECK(nyquist.err.find("below half the model's sampling rate") != std::string::npos);
}

TEST_CASE("linearize: poles within the tolerance of the unit circle are marginal, on either side", "[linearize]") {
  const auto pole = [](std::complex<double> z) { return Pole{z, {}, "x"}; };
  CHECK(classify(pole(0.0)) == PoleKind::Delay);
  CHECK(classify(pole(0.999)) == PoleKind::Stable);
  CHECK(classify(pole(1 - 2 * kMarginalTolerance)) == PoleKind::Stable);
  CHECK(classify(pole(0.9999994)) == PoleKind::Marginal);  // a free integrator through float rounding
  CHECK(classify(pole(1.0000006)) == PoleKind::Marginal);
  CHECK(classify(pole(1 + 2 * kMarginalTolerance)) == PoleKind::Unstable);
  CHECK(classify(pole(std::polar(1.0, 0.3))) == PoleKind::Marginal);
  CHECK(classify(pole(0.9999994), 1e-7) == PoleKind::Stable);  // the tolerance is the caller's

  CHECK(describe_marginal(pole(0.9999994), 1e-3) == "free integrator (x)");
  CHECK(describe_marginal(pole(-1.0), 1e-3) == "sign flip every period (x)");
  // arg z = 2π·f·T: 0.3 rad per 1 ms period is 47.75 Hz
  CHECK(describe_marginal(pole(std::polar(1.0, 0.3)), 1e-3) == "undamped oscillation at 47.75 Hz (x)");
}

namespace {

// An integrator nothing closes a loop around, beside a stable PT1: the integrator's pole is z = 1.
constexpr const char* kFreeIntegrator = R"(
<chart name="free" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface><input name="u" default="0.5"/></interface>
  <blocks>
    <block type="INT" name="angle"><pin name="X" input="u"/><pin name="TI" value="1s"/></block>
    <block type="PT1" name="lag"><pin name="X" input="u"/><pin name="T" value="10ms"/></block>
  </blocks>
</chart>)";

}  // namespace

TEST_CASE("linearize: a free integrator is a marginal pole named by its state", "[linearize]") {
  const auto c = must_compile(kFreeIntegrator);
  LinearizeOptions o;
  o.at_ns = 100'000'000;
  const LinearModel m = must_linearize(c, o);
  std::size_t marginal = 0, stable = 0;
  for (const Pole& p : poles(m)) {
    INFO(p.z << " " << p.dominant);
    if (classify(p) == PoleKind::Marginal) {
      ++marginal;
      CHECK(describe_marginal(p, m.period_s).rfind("free integrator (angle", 0) == 0);
    } else if (classify(p) == PoleKind::Stable) {
      ++stable;
      CHECK(std::abs(p.z) == Approx(1 - 1e-3 / 10e-3).epsilon(1e-5));  // PT1: 1 − TA/T
    }
  }
  CHECK(marginal == 1);
  CHECK(stable == 1);
}

TEST_CASE("fbchart linearize: a marginal chart exits 3 and names its free integrators", "[linearize][cli]") {
  const TempDir dir;
  const std::string chart = dir.write("free.xml", kFreeIntegrator);
  const auto r = run_fbchart("linearize " + chart + " --at 100ms");
  INFO(r.out << r.err);
  CHECK(r.exit_code == 3);
  CHECK(r.out.find("MARGINAL: 1 pole(s) on the unit circle (within 1e-05 of |z| = 1)") != std::string::npos);
  CHECK(r.out.find("free integrator (angle") != std::string::npos);
  CHECK(r.out.find("stable: every pole") == std::string::npos);
  const auto loose = run_fbchart("linearize " + chart + " --at 100ms --marginal-tol 0.5");
  CHECK(loose.exit_code == 2);
  CHECK(loose.err.find("--marginal-tol must lie in [0, 0.5)") != std::string::npos);
}
