// The paper's experiments (deml.md §5) and the DEML structure's theory (§3),
// each with a stated tolerance.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "engine/compiler.hpp"
#include "runtime/sim/experiment_report.hpp"
#include "runtime/sim/simulation.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

namespace {

struct Ran {
  std::shared_ptr<const CompiledChart> chart;
  TraceTable table;
  std::vector<SummaryFigure> figures;
  std::optional<std::string> fault;
};

Ran run_experiment(const std::string& file, std::map<std::string, std::string> set = {},
                   const std::string& duration = "", const std::vector<std::string>& trace = {}) {
  CompileOptions o;
  o.overrides = std::move(set);
  Diagnostics d;
  Ran r;
  r.chart = compile_file(source_dir() + "/" + file, o, d);
  INFO(diag_text(d));
  REQUIRE(r.chart);
  std::ostringstream err;
  const auto plan = plan_run(*r.chart, duration, "", trace, err);
  INFO(err.str());
  REQUIRE(plan);
  const RunResult res = simulate(r.chart, *plan);
  r.fault = res.fault;
  r.table = to_table(res.trace, r.chart->base_clock_ns);
  r.figures = res.figures;
  return r;
}

double figure(const Ran& r, const char* name) {
  const SummaryFigure* f = find_figure(r.figures, name);
  INFO(name);
  REQUIRE(f);
  return f->value;
}

const std::vector<double>& column(const Ran& r, const char* name) {
  const int c = r.table.find(name);
  INFO(name);
  REQUIRE(c >= 0);
  return r.table.columns[static_cast<std::size_t>(c)];
}

}  // namespace

TEST_CASE("Figs. 7-9: the load torque grows with Jem, at 5·Jm the DUT reaches 8 N·m, at 3·Jm it does not",
          "[deml][experiments]") {
  const Ran f7 = run_experiment("charts/experiments/fig07.xml");
  const Ran f8 = run_experiment("charts/experiments/fig08.xml");
  const Ran f9 = run_experiment("charts/experiments/fig09.xml");
  for (const Ran* r : {&f7, &f8, &f9}) {
    CHECK_FALSE(r->fault);
    CHECK(figure(*r, "chart_error_max") < 6.0);  // rpm: the bench follows the emulated load
    CHECK(figure(*r, "saturation_time") == 0);
  }
  CHECK(figure(f7, "dyno_torque_peak") < figure(f8, "dyno_torque_peak"));
  CHECK(figure(f8, "dyno_torque_peak") < figure(f9, "dyno_torque_peak"));
  CHECK(figure(f7, "dut_torque_peak") < figure(f8, "dut_torque_peak"));
  CHECK(figure(f9, "dut_torque_peak") == Approx(8.0).margin(0.01));  // at its limit
  CHECK(figure(f8, "dut_torque_peak") < 7.5);                         // clearly below it
  // During the ramp the DUT accelerates Jem: about Jem·α + Bem·ω, α = 1200 rpm/s = 125.7 rad/s².
  CHECK(figure(f7, "dut_torque_peak") == Approx(0.0112 * 125.66 + 0.01 * 125.66).epsilon(0.05));
}

TEST_CASE("Fig. 14: the dyno torque reference saturates, tracking is lost, the loop stays bounded and recovers",
          "[deml][experiments]") {
  // As Fig. 13 with the ramp one second longer (1 s ... 5 s), then braking from 6 s. The paper: the
  // torque reference saturates at about 6.2 s, tracking recovers at about 6.5 s.
  const Ran r = run_experiment("charts/experiments/fig14.xml");
  CHECK_FALSE(r.fault);
  const auto& nset = column(r, "n_set");
  const auto& nr = column(r, "n_r");
  const auto& nem = column(r, "n_em");
  const auto& sat = column(r, "saturated");
  auto at = [&](double t) { return static_cast<std::size_t>(std::lround(t / 0.001)); };
  CHECK(nset[at(5.0)] == Approx(400).margin(0.5));  // Fig. 13's 100 rpm/s for one second more
  CHECK(nset[at(4.0)] == Approx(300).margin(0.5));
  std::optional<double> first_sat, recovered;
  for (std::size_t k = 0; k < nr.size(); ++k) {
    REQUIRE(std::abs(nr[k]) < 1000);  // bounded
    REQUIRE(std::abs(nem[k]) < 1000);
    if (sat[k] != 0 && !first_sat) first_sat = r.table.time[k];
    if (std::abs(nr[k] - nem[k]) > 10) recovered = r.table.time[k];  // the last time tracking is off by 10 rpm
  }
  REQUIRE(first_sat);
  REQUIRE(recovered);
  WARN("Fig. 14: saturated from " << *first_sat << " s, tracking within 10 rpm again from " << *recovered << " s");
  CHECK(*first_sat == Approx(6.2).margin(0.15));  // measured: 6.08 s
  CHECK(*recovered == Approx(6.5).margin(0.2));   // measured: 6.58 s
  CHECK(figure(r, "saturation_first") == Approx(*first_sat).margin(0.001));
  CHECK(figure(r, "saturation_time") > 0.3);
  CHECK(figure(r, "saturation_time") < 1.0);
  double worst_before = 0;  // emulation works until the braking
  for (std::size_t k = 0; k < at(6.0); ++k) worst_before = std::max(worst_before, std::abs(nr[k] - nem[k]));
  CHECK(worst_before < 10);
}

TEST_CASE("Fig. 15: tracking at 62.8 rad/s, amplitude ratio and phase of ωr/ωem", "[deml][experiments]") {
  const Ran r = run_experiment("charts/experiments/fig15.xml");
  CHECK_FALSE(r.fault);
  const double gain = figure(r, "tracking_gain"), phase = figure(r, "tracking_phase");
  WARN("Fig. 15 at 10 Hz: |ωr/ωem| = " << gain << ", phase " << phase << " deg");
  CHECK(gain > 0.75);  // within the estimator's bandwidth (-2.5 dB)
  CHECK(gain < 1.1);
  CHECK(std::abs(phase) < 10);
  CHECK(figure(r, "emulated_amplitude") > 2);  // rpm: there is something to track
}

TEST_CASE("ideal bench: ωr tracks ωem, and with Jem = Jm, Bem = Bm the dyno torque is Text only",
          "[deml][experiments]") {
  // Fine sampling: the DEML chart at 125 µs, torque loops ideal, no bench friction.
  const Ran r = run_experiment("charts/experiments/ideal_bench.xml", {{"Ts", "125us"}}, "3s");
  const auto& w = column(r, "omega_r");
  const auto& wem = column(r, "omega_em");
  const auto& tl = column(r, "Tl");
  const auto& text = column(r, "Text");
  double worst = 0, worst_tl = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    worst = std::max(worst, std::abs(w[k] - wem[k]));
    if (r.table.time[k] > 2.5) worst_tl = std::max(worst_tl, std::abs(tl[k] - text[k]));
  }
  CHECK(worst < 0.05);      // rad/s, over the whole run, through the ramp and the Text step
  CHECK(worst_tl < 1e-3);   // N·m, once the transients are over
  CHECK(text.back() == 3);
}

namespace {

// F1(s) of deml.md (5) as a state-space model: ωr = F1·ωem.
struct F1Model {
  Eigen::Matrix2d a;
  Eigen::Vector2d b, c;
  double d;
  F1Model(double jm, double bm, double jh, double bh, double k, double h) {
    const double a1 = (bm + h + jh * k) / jm, a0 = k * (bh + h) / jm;
    const double n2 = jh / jm, n1 = (bh + h + jh * k) / jm, n0 = k * (bh + h) / jm;
    d = n2;  // F1 = d + (c1·s + c0)/(s² + a1·s + a0)
    a << 0, 1, -a0, -a1;
    b << 0, 1;
    c << n0 - d * a0, n1 - d * a1;
  }
};

}  // namespace

TEST_CASE("parameter mismatch Jm = 1.3·Ĵm, Bm = 2·B̂m: ωr follows F1(s)·ωem of deml.md", "[deml][experiments]") {
  const double jh = 0.0112, bh = 0.01, k = 50, h = 1.3, jm = 1.3 * jh, bm = 2 * bh;
  const Ran r = run_experiment("charts/experiments/ideal_bench.xml",
                               {{"Ts", "125us"}, {"Jm", "0.01456"}, {"Bm", "0.02"}, {"Text_amp", "0"}}, "2s");
  const auto& w = column(r, "omega_r");
  const auto& wem = column(r, "omega_em");
  // Independent: integrate F1's state space (RK4, 8 substeps per 125 µs sample) driven by the simulated
  // ωem, linearly interpolated.
  const F1Model f(jm, bm, jh, bh, k, h);
  Eigen::Vector2d x = Eigen::Vector2d::Zero();
  const double dt = r.table.sample_s(), hstep = dt / 8;
  double worst = 0, scale = 0;
  for (std::size_t n = 0; n + 1 < w.size(); ++n) {
    const double pred = f.c.dot(x) + f.d * wem[n];
    worst = std::max(worst, std::abs(pred - w[n]));
    scale = std::max(scale, std::abs(w[n] - wem[n]));
    for (int s = 0; s < 8; ++s) {
      auto u = [&](double tau) { return wem[n] + (wem[n + 1] - wem[n]) * tau / dt; };
      const double t0 = s * hstep;
      auto fx = [&](const Eigen::Vector2d& xx, double tau) -> Eigen::Vector2d { return f.a * xx + f.b * u(tau); };
      const Eigen::Vector2d k1 = fx(x, t0), k2 = fx(x + hstep / 2 * k1, t0 + hstep / 2),
                            k3 = fx(x + hstep / 2 * k2, t0 + hstep / 2), k4 = fx(x + hstep * k3, t0 + hstep);
      x += hstep / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  INFO("max |ωr − ωem| = " << scale << " rad/s, max |ωr − F1·ωem| = " << worst << " rad/s");
  CHECK(scale > 0.1);           // the mismatch shows: ωr does not simply equal ωem
  CHECK(worst < 0.02 * scale);  // and F1 predicts it within 2 % of its size
}

TEST_CASE("Fig. 15: a --duration that leaves the tracking fit less than one period is refused, as in the file",
          "[deml][experiments][cli]") {
  // The fit runs from detailFrom = 3 s at 10 Hz: 3.05 s leaves half a period, 1.2 s none.
  for (const char* d : {"3.05s", "1.2s"}) {
    TempDir dir;
    const auto r = run_fbchart(std::string("run charts/experiments/fig15.xml --duration ") + d + " --out " + dir.file("o"));
    INFO(r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(fmt::format("error: --duration {}: the tracking figures at 10 Hz are fitted from "
                                                  "3 s to the end",
                                                  d)) &&
                          Catch::Contains("less than one period (0.1 s); run at least until 3.1 s"));
    CHECK_FALSE(std::filesystem::exists(dir.file("o")));
  }
}
