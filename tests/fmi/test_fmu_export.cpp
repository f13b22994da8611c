// fbchart export --to fmu (issue 35): the FMU run by a host that knows only FMI 2.0's C functions
// (tests/support/fmu_host.hpp) gives, tick for tick, the bits `fbchart run` gives; and the FMU
// refuses what the standard says it must (another GUID, a step that is no whole number of ticks,
// calls out of their order, setting an output).
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tests/support/chart_fixture.hpp"
#include "tests/support/fmu_host.hpp"

using namespace fbc::testing;

namespace {

std::string exported_fmu(const TempDir& dir, const std::string& chart, const std::string& options = "") {
  const std::string fmu = dir.file("chart.fmu");
  const auto r = run_fbchart(fmt::format("export --to fmu {} {} -o {}", quoted(chart), options, quoted(fmu)));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return fmu;
}

// fbchart run's trace rows (cells after the time), every tick.
std::vector<std::vector<std::string>> fmu_reference_rows(const TempDir& dir, const std::string& chart,
                                                         const std::string& options) {
  const auto r = run_fbchart(fmt::format("run {} {} -o {}", quoted(chart), options, quoted(dir.file("ref"))));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::vector<std::vector<std::string>> rows;
  for (const auto& line : csv_lines(file_contents(dir.file("ref/trace.csv")))) {
    if (line.empty() || line[0] == '#' || line.rfind("time", 0) == 0) continue;
    auto cells = split_at(line, ',');
    cells.erase(cells.begin());
    rows.push_back(cells);
  }
  return rows;
}

// A trace cell as the FMU's value would print: REAL as float, LREAL as double, BOOL 0/1.
bool same_value(const std::string& cell, double fmu, bool is_float) {
  if (is_float) return std::stof(cell) == static_cast<float>(fmu) && static_cast<double>(static_cast<float>(fmu)) == fmu;
  return std::stod(cell) == fmu;
}

}  // namespace

TEST_CASE("fmu export: deml.xml's DEML loop in an FMI 2.0 host gives fbchart run's bits, tick for tick",
          "[fmi][issue35]") {
  TempDir dir;
  const std::string chart = source_dir() + "/charts/deml/deml.xml";
  const auto unpacked = unpack_fmu(exported_fmu(dir, chart), dir.file("fmu"));
  const std::string guid = FmuHost::model_attribute(unpacked, "guid");
  REQUIRE(guid.size() == 38);
  CHECK(FmuHost::model_attribute(unpacked, "modelIdentifier") == "deml");
  CHECK(FmuHost::model_attribute(unpacked, "stepSize") == "0.000125");

  // Inputs each tick (values exact in float, written exactly), as a file for fbchart run and as
  // fmi2SetReal calls for the FMU.
  const int ticks = 4000;
  std::mt19937 rng(35);
  std::uniform_real_distribution<float> w(-150.0F, 150.0F), t(-6.0F, 6.0F);
  std::vector<std::array<double, 3>> in(ticks);
  std::string csv = "time [s],omega_r [rad/s],Tm_hat [N·m],Text [N·m]\n";
  for (int k = 0; k < ticks; ++k) {
    // Held for 40 ticks, so the 1 ms group sees each value and the estimator settles between.
    if (k % 40 == 0) in[k] = {w(rng), t(rng), t(rng)};
    else in[k] = in[k - 1];
    csv += fmt::format("{:.9f},{:.17g},{:.17g},{:.17g}\n", k * 125e-6, in[k][0], in[k][1], in[k][2]);
  }
  const auto ref = fmu_reference_rows(dir, chart,
                                      fmt::format("--inputs {} --duration {}us --sample 125us --trace "
                                                  "Tl_ref,omega_em,e,saturated",
                                                  quoted(dir.write("in.csv", csv)), ticks * 125));
  REQUIRE(ref.size() == ticks);

  FmuHost host(unpacked, "deml");
  CHECK(std::string(host.fmi2GetVersion()) == "2.0");
  REQUIRE(host.instantiate(unpacked, guid));
  REQUIRE(host.fmi2SetupExperiment(host.c, fmi2False, 0, 0, fmi2False, 0) == fmi2OK);
  REQUIRE(host.fmi2EnterInitializationMode(host.c) == fmi2OK);
  REQUIRE(host.fmi2ExitInitializationMode(host.c) == fmi2OK);
  // Value references: inputs 1-3 (omega_r, Tm_hat, Text), outputs 4-7 (Tl_ref, omega_em, e, saturated).
  const fmi2ValueReference in_vr[] = {1, 2, 3}, out_vr[] = {4, 5, 6}, sat_vr[] = {7};
  int mismatches = 0, first = -1;
  fmi2FMUstate saved = nullptr;
  std::vector<std::array<double, 4>> after_save;
  for (int k = 0; k < ticks; ++k) {
    REQUIRE(host.fmi2SetReal(host.c, in_vr, 3, in[k].data()) == fmi2OK);
    REQUIRE(host.fmi2DoStep(host.c, k * 125e-6, 125e-6, fmi2True) == fmi2OK);
    double out[3];
    fmi2Boolean sat = 0;
    REQUIRE(host.fmi2GetReal(host.c, out_vr, 3, out) == fmi2OK);
    REQUIRE(host.fmi2GetBoolean(host.c, sat_vr, 1, &sat) == fmi2OK);
    bool same = true;
    for (int j = 0; j < 3; ++j) same = same && same_value(ref[k][j], out[j], true);
    same = same && ref[k][3] == (sat ? "1" : "0");
    if (!same && first < 0) first = k;
    mismatches += same ? 0 : 1;
    if (k == 1999) REQUIRE(host.fmi2GetFMUstate(host.c, &saved) == fmi2OK);
    if (k >= 2000 && k < 2100) after_save.push_back({out[0], out[1], out[2], static_cast<double>(sat)});
  }
  INFO("first differing tick " << first);
  CHECK(mismatches == 0);

  // Back to the state after tick 1999: the next 100 ticks again, to the bit.
  REQUIRE(host.fmi2SetFMUstate(host.c, saved) == fmi2OK);
  for (int k = 2000; k < 2100; ++k) {
    REQUIRE(host.fmi2SetReal(host.c, in_vr, 3, in[k].data()) == fmi2OK);
    REQUIRE(host.fmi2DoStep(host.c, k * 125e-6, 125e-6, fmi2True) == fmi2OK);
    double out[3];
    REQUIRE(host.fmi2GetReal(host.c, out_vr, 3, out) == fmi2OK);
    CHECK(std::memcmp(out, after_save[static_cast<std::size_t>(k - 2000)].data(), sizeof out) == 0);
  }
  REQUIRE(host.fmi2FreeFMUstate(host.c, &saved) == fmi2OK);
  CHECK(saved == nullptr);
  CHECK(host.fmi2Terminate(host.c) == fmi2OK);
}

TEST_CASE("fmu export: fig13's chart (drives and mechanics inside, LREAL outputs) in the host, 8 ticks a step",
          "[fmi][issue35]") {
  TempDir dir;
  const std::string chart = source_dir() + "/charts/experiments/fig13.xml";
  const auto unpacked = unpack_fmu(exported_fmu(dir, chart), dir.file("fmu"));
  const std::string guid = FmuHost::model_attribute(unpacked, "guid");
  const double base = std::stod(FmuHost::model_attribute(unpacked, "stepSize"));
  const int steps = 400;
  const auto ref = fmu_reference_rows(
      dir, chart,
      fmt::format("--duration {}ns --sample {}ns --trace n_set,n_r,n_em,T_dut,T_dyno,saturated",
                  static_cast<long long>(std::llround(steps * 8 * base * 1e9)), static_cast<long long>(std::llround(8 * base * 1e9))));
  REQUIRE(ref.size() == steps);
  FmuHost host(unpacked, FmuHost::model_attribute(unpacked, "modelIdentifier"));
  REQUIRE(host.instantiate(unpacked, guid));
  REQUIRE(host.fmi2EnterInitializationMode(host.c) == fmi2OK);
  REQUIRE(host.fmi2ExitInitializationMode(host.c) == fmi2OK);
  const fmi2ValueReference real_vr[] = {1, 2, 3}, lreal_vr[] = {4, 5};
  int mismatches = 0;
  for (int s = 0; s < steps; ++s) {
    // One communication step of 8 ticks: the trace row of its first tick is the previous step's
    // last; fbchart's row s, sampled every 8 ticks, is after tick 8 s.
    double r[3], l[2];
    if (s == 0) {
      REQUIRE(host.fmi2DoStep(host.c, 0, base, fmi2True) == fmi2OK);
    } else {
      REQUIRE(host.fmi2DoStep(host.c, (8.0 * (s - 1) + 1) * base, 8 * base, fmi2True) == fmi2OK);
    }
    REQUIRE(host.fmi2GetReal(host.c, real_vr, 3, r) == fmi2OK);
    REQUIRE(host.fmi2GetReal(host.c, lreal_vr, 2, l) == fmi2OK);
    bool same = true;
    for (int j = 0; j < 3; ++j) same = same && same_value(ref[s][j], r[j], true);
    for (int j = 0; j < 2; ++j) same = same && same_value(ref[s][3 + j], l[j], false);
    mismatches += same ? 0 : 1;
  }
  CHECK(mismatches == 0);
}

TEST_CASE("fmu export: the FMU refuses another GUID, a step of no whole tick, calls out of order and a set output",
          "[fmi][issue35]") {
  TempDir dir;
  const std::string chart = source_dir() + "/charts/deml/deml.xml";
  const auto unpacked = unpack_fmu(exported_fmu(dir, chart), dir.file("fmu"));
  const std::string guid = FmuHost::model_attribute(unpacked, "guid");
  {
    FmuHost host(unpacked, "deml");
    CHECK_FALSE(host.instantiate(unpacked, "{00000000-0000-0000-0000-000000000000}"));
    REQUIRE_FALSE(host.log.empty());
    CHECK_THAT(host.log.back(), Catch::Contains("GUID {00000000-0000-0000-0000-000000000000} is not this FMU's"));
  }
  FmuHost host(unpacked, "deml");
  REQUIRE(host.instantiate(unpacked, guid));
  CHECK(host.fmi2DoStep(host.c, 0, 125e-6, fmi2True) == fmi2Error);  // before initialization
  CHECK_THAT(host.log.back(), Catch::Contains("not after fmi2ExitInitializationMode"));
  REQUIRE(host.fmi2EnterInitializationMode(host.c) == fmi2OK);
  REQUIRE(host.fmi2ExitInitializationMode(host.c) == fmi2OK);
  CHECK(host.fmi2DoStep(host.c, 0, 100e-6, fmi2True) == fmi2Error);
  CHECK_THAT(host.log.back(), Catch::Contains("is not a whole number of the chart's base clock"));
  CHECK(host.fmi2DoStep(host.c, 0.5, 125e-6, fmi2True) == fmi2Error);
  CHECK_THAT(host.log.back(), Catch::Contains("is not the FMU's time 0"));
  const fmi2ValueReference out_vr[] = {4};
  const double v = 1.0;
  CHECK(host.fmi2SetReal(host.c, out_vr, 1, &v) == fmi2Error);
  CHECK_THAT(host.log.back(), Catch::Contains("Tl_ref is an output: it cannot be set"));
  const fmi2ValueReference bad_vr[] = {999};
  double x = 0;
  CHECK(host.fmi2GetReal(host.c, bad_vr, 1, &x) == fmi2Error);
  const double nan = std::nan("");
  const fmi2ValueReference in_vr[] = {1};
  CHECK(host.fmi2SetReal(host.c, in_vr, 1, &nan) == fmi2Error);
  // A whole step still runs after the refusals, and reset starts again at time 0.
  CHECK(host.fmi2DoStep(host.c, 0, 250e-6, fmi2True) == fmi2OK);
  CHECK(host.fmi2Reset(host.c) == fmi2OK);
  REQUIRE(host.fmi2EnterInitializationMode(host.c) == fmi2OK);
  REQUIRE(host.fmi2ExitInitializationMode(host.c) == fmi2OK);
  CHECK(host.fmi2DoStep(host.c, 0, 125e-6, fmi2True) == fmi2OK);
}

TEST_CASE("fmu export: resources edited after the export are refused at instantiation", "[fmi][issue35]") {
  TempDir dir;
  const auto unpacked = unpack_fmu(exported_fmu(dir, source_dir() + "/charts/deml/deml.xml"), dir.file("fmu"));
  const std::string guid = FmuHost::model_attribute(unpacked, "guid");
  std::string text = file_contents((unpacked / "resources" / "deml.xml").string());
  text += "\n<!-- edited -->\n";
  std::ofstream((unpacked / "resources" / "deml.xml").string(), std::ios::binary) << text;
  FmuHost host(unpacked, "deml");
  CHECK_FALSE(host.instantiate(unpacked, guid));
  REQUIRE_FALSE(host.log.empty());
  CHECK_THAT(host.log.back(), Catch::Contains("the chart was changed after the export"));
}

TEST_CASE("fmu export: --fmu-local shows a block's connector as a local variable the host reads", "[fmi][issue35]") {
  TempDir dir;
  const std::string chart = source_dir() + "/charts/deml/deml.xml";
  const auto unpacked = unpack_fmu(exported_fmu(dir, chart, "--fmu-local load.omega.Y"), dir.file("fmu"));
  const std::string md = file_contents((unpacked / "modelDescription.xml").string());
  CHECK_THAT(md, Catch::Contains("name=\"load.omega.Y\""));
  CHECK_THAT(md, Catch::Contains("causality=\"local\" variability=\"discrete\" initial=\"calculated\""));
  const auto bad = run_fbchart(fmt::format("export --to fmu {} --fmu-local nosuch.Y -o {}", quoted(chart),
                                           quoted(dir.file("bad.fmu"))));
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("--fmu-local nosuch.Y: no such signal"));
  CHECK_FALSE(std::filesystem::exists(dir.file("bad.fmu")));
}
