// Issue 33: an experiment on any chart. The step-response figures of reference/actual against
// closed forms of a PT1 and a PT2, every traced signal in the plot, trace= adding to the outputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "tests/support/chart_fixture.hpp"

using fbc::testing::csv_lines;
using fbc::testing::file_contents;
using fbc::testing::quoted;
using fbc::testing::run_fbchart;
using fbc::testing::split_at;
using fbc::testing::TempDir;

namespace {

// A lag of the reference w = 1 rad/s, traced with a signal of another unit.
std::string step_chart(const std::string& lag, const std::string& extra = "") {
  return fmt::format(R"(<chart name="step" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters><param name="w" value="1" unit="rad/s"/></parameters>
  <interface><output name="y" unit="rad/s" from="lag.Y"/><output name="torque" unit="N·m" from="k.Y"/></interface>
  <blocks>
    {}
    <block type="MUL" name="k"><pin name="X1" from="lag.Y"/><pin name="X2" value="0.5"/></block>
  </blocks>
  <experiment duration="3s" reference="w" actual="y"{}/>
</chart>
)",
                     lag, extra);
}

std::map<std::string, double> step_figures(const TempDir& dir, const std::string& name, const std::string& xml) {
  const auto r = run_fbchart("run " + quoted(dir.write(name + ".xml", xml)) + " --out " + quoted(dir.file(name)));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::map<std::string, double> f;
  for (const auto& line : csv_lines(file_contents(dir.file(name + "/summary.csv")))) {
    if (line.empty() || line[0] == '#' || line.rfind("figure,", 0) == 0) continue;
    const auto cells = split_at(line, ',');
    f[cells[0]] = std::stod(cells[1]);
  }
  return f;
}

}  // namespace

TEST_CASE("step response of a PT1: rise, settling, IAE, ISE, ITAE as the closed forms give them",
          "[sim][experiments][issue33]") {
  // y = 1 − e^(−t/T): rise 10 → 90 % = T ln 9, 2 % band = T ln 50, IAE = T, ISE = T/2, ITAE = T².
  // The discrete PT1 at TA = T/100 differs by O(TA/T): 2 % is the tolerance, 1 ms the times'.
  TempDir dir;
  const double T = 0.1;
  const auto f = step_figures(dir, "pt1", step_chart(R"(<block type="PT1" name="lag"><pin name="X" param="w"/><pin name="T" value="100ms"/></block>)"));
  CHECK(f.at("rise_time") == Approx(T * std::log(9.0)).margin(0.002));
  CHECK(f.at("settling_time") == Approx(T * std::log(50.0)).margin(0.002));
  CHECK(f.at("overshoot") == 0);
  CHECK(f.at("iae") == Approx(T).epsilon(0.02));
  CHECK(f.at("ise") == Approx(T / 2).epsilon(0.02));
  CHECK(f.at("itae") == Approx(T * T).epsilon(0.02));
  // e^(−30) after 3 s; in float32 the lag stops where (TA/T)·e is below half an ulp of y: e < 2^-25/0.01.
  CHECK(std::abs(f.at("steady_state_error")) < 4e-6);
}

TEST_CASE("step response of a PT2 with D = 0.5: overshoot, peak time and ISE as the closed forms give them",
          "[sim][experiments][issue33]") {
  // ω0 = 1/T = 10 rad/s, D = 0.5: overshoot e^(−πD/√(1−D²)) = 16.30 %, peak time π/(ω0√(1−D²)) = 0.3628 s,
  // ISE = (1 + 4D²)/(4Dω0) = 0.1 (rad/s)²·s; the semi-implicit discrete form at TA = T/100 within 2 %.
  TempDir dir;
  const double D = 0.5, w0 = 10;
  const auto f = step_figures(
      dir, "pt2", step_chart(R"(<block type="PT2" name="lag"><pin name="X" param="w"/><pin name="T" value="100ms"/><pin name="D" value="0.5"/></block>)",
                             R"( band="2%")"));
  CHECK(f.at("overshoot") == Approx(100 * std::exp(-std::numbers::pi * D / std::sqrt(1 - D * D))).epsilon(0.02));
  CHECK(f.at("peak_time") == Approx(std::numbers::pi / (w0 * std::sqrt(1 - D * D))).margin(0.003));
  CHECK(f.at("peak") == Approx(1 + std::exp(-std::numbers::pi * D / std::sqrt(1 - D * D))).epsilon(0.005));
  CHECK(f.at("ise") == Approx((1 + 4 * D * D) / (4 * D * w0)).epsilon(0.02));
  // The response stays within its envelope e^(−Dω0 t)/√(1−D²): inside 2 % from ln(50/√(1−D²))/(Dω0) = 0.811 s.
  CHECK(f.at("settling_time") <= std::log(50.0 / std::sqrt(1 - D * D)) / (D * w0) + 0.002);
  CHECK(f.at("settling_time") > 0.5);
}

TEST_CASE("an experiment without the dynamometer's roles: a plot of every traced signal, trace= adds to the outputs",
          "[sim][experiments][issue33]") {
  TempDir dir;
  const std::string chart = dir.write(
      "any.xml", step_chart(R"(<block type="PT1" name="lag"><pin name="X" param="w"/><pin name="T" value="100ms"/></block>)",
                            R"( trace="k.X2")"));
  auto r = run_fbchart("run " + quoted(chart) + " --out " + quoted(dir.file("a")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::string header;
  for (const auto& l : csv_lines(file_contents(dir.file("a/trace.csv"))))
    if (header.empty() && !l.empty() && l[0] != '#') header = l;
  // The roles, what trace= names, then the chart's outputs.
  CHECK(header == "time [s],w [rad/s],y [rad/s],k.X2,torque [N·m]");
  const std::string svg = file_contents(dir.file("a/plot.svg"));
  CHECK_THAT(svg, Catch::Contains(">Step response<") && Catch::Contains(">N·m<") && Catch::Contains(">Signals<"));
  // The time axis ends labelled: the last row is 2.999 s of the 3 s run, the axis goes on to 3.
  CHECK_THAT(svg, Catch::Contains("text-anchor=\"middle\">3.0</text>"));
  // An experiment whose roles give no figure says so.
  const std::string none = dir.write("none.xml", R"(<chart name="none" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface><output name="y" from="a.Y"/></interface>
  <blocks><block type="ADD" name="a"><pin name="X1" value="1"/></block></blocks>
  <experiment duration="10ms"/>
</chart>
)");
  r = run_fbchart("run " + quoted(none) + " --out " + quoted(dir.file("n")));
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("note: the experiment's roles give no figure") && Catch::Contains("reference="));
  CHECK_THAT(file_contents(dir.file("n/plot.svg")), Catch::Contains("<polyline"));
  // A reference without its actual is an error at the experiment.
  std::string text = step_chart(R"(<block type="PT1" name="lag"><pin name="X" param="w"/></block>)");
  text.replace(text.find(R"( actual="y")"), 11, "");
  r = run_fbchart("check " + quoted(dir.write("half2.xml", text)));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("<experiment>: reference is given without actual"));
}

TEST_CASE("a plot groups by quantity: units inferred through SUB, PT1 and LIM, BOOLs in a panel of their own",
          "[sim][experiments][units][issue33]") {
  TempDir dir;
  const std::string chart = dir.write("q.xml", R"(<chart name="q" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters>
    <param name="w_ref" value="10" unit="rad/s"/>
    <param name="F_max" value="2kN" unit="N"/>
  </parameters>
  <blocks>
    <block type="PT1" name="w"><pin name="X" param="w_ref"/><pin name="T" value="50ms"/></block>
    <block type="SUB" name="e"><pin name="X1" param="w_ref"/><pin name="X2" from="w.Y"/></block>
    <block type="MUL" name="f"><pin name="X1" from="e.Y"/><pin name="X2" value="400"/></block>
    <block type="LIM" name="f_lim"><pin name="X" from="f.Y"/><pin name="LU" param="F_max"/></block>
  </blocks>
  <experiment duration="300ms" reference="w_ref" actual="w.Y" trace="e.Y,f_lim.Y,f_lim.QU"/>
</chart>
)");
  const auto r = run_fbchart("run " + quoted(chart) + " --out " + quoted(dir.file("o")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::string header;
  for (const auto& l : csv_lines(file_contents(dir.file("o/trace.csv"))))
    if (header.empty() && !l.empty() && l[0] != '#') header = l;
  CHECK(header == "time [s],w_ref [rad/s],w.Y [rad/s],e.Y [rad/s],f_lim.Y [N],f_lim.QU");
  const std::string svg = file_contents(dir.file("o/plot.svg"));
  // The error joins the speeds' panel, the limited force has its own, the flag the logic panel.
  CHECK_THAT(svg, Catch::Contains(">rad/s<") && Catch::Contains(">N<") && Catch::Contains(">Logic<"));
  CHECK_THAT(svg, !Catch::Contains(">Signals<"));
}
