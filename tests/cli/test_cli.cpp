// The fbchart command line, end to end, as a user runs it.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "tests/support/chart_fixture.hpp"

using namespace fbc::testing;
namespace fs = std::filesystem;

namespace {


const char* const kSmall = kRampChart;

}  // namespace

TEST_CASE("check: ok with a summary, exit 0", "[cli]") {
  const auto r = run_fbchart("check charts/deml/deml.xml");
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("ok: chart 'deml': 21 blocks, 1 runtime group(s), base clock 125 µs"));
  CHECK_THAT(r.out, Catch::Contains("group 1 (1 ms): every 8 base-clock tick(s), 21 block(s)"));
  CHECK_THAT(r.out, Catch::Contains("    k = 50 rad/s"));
}

TEST_CASE("check: every error at once with file:line:column, exit 2", "[cli]") {
  TempDir dir;
  const auto p = dir.write("bad.xml", R"(<chart name="bad" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="INTT" name="a"/>
    <block type="ADD" name="b"><pin name="X9" value="1"/></block>
  </blocks>
</chart>
)");
  const auto r = run_fbchart("check '" + p + "'");
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  const auto l = lines_of(r.err);
  REQUIRE(l.size() == 3);
  CHECK(l[0] == p + ":4:12: error: <block> 'a': unknown block type 'INTT'; nearest: 'INT'");
  CHECK_THAT(l[1], Catch::StartsWith(p + ":5:32: error: <pin> b.X9: ADD has no connector 'X9'"));
  CHECK(l[2] == p + ": 2 error(s), 0 warning(s)");
}

TEST_CASE("check: a missing file is an error, not a crash", "[cli]") {
  const auto r = run_fbchart("check no/such/chart.xml");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("no/such/chart.xml: error: cannot read chart file 'no/such/chart.xml': no such file"));
}

TEST_CASE("run: a CSV trace with units, one row per sample, and a summary line", "[cli]") {
  TempDir dir;
  const auto chart = dir.write("small.xml", kSmall);
  const auto out = dir.file("out");
  const auto r = run_fbchart("run '" + chart + "' --duration 20ms --trace ramp.Y,w,rate,ramp.QU --out '" + out + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("ran 'small' for 20 ms: 80 ticks of 250 µs; group 1 (1 ms) 20x; traced 4 "
                                      "signal(s) x 20 rows to "));
  const auto csv = csv_lines(file_contents(out + "/trace.csv"));
  REQUIRE(csv.size() == 21);
  // ramp.Y integrates rate (rad/s) with TI = 1 s: its unit is inferred (engine/compile_units.cpp).
  CHECK(csv[0] == "time [s],ramp.Y [rad],w [rad/s],rate [rad/s],ramp.QU");
  // Row k is taken after the group's k-th execution at t = k ms: Y = (k+1) * 2 * 0.001 in float32.
  for (int k = 0; k < 20; ++k) {
    const auto f = split_at(csv[static_cast<std::size_t>(k + 1)], ',');
    REQUIRE(f.size() == 5);
    CHECK(std::stod(f[0]) == Approx(k * 1e-3).margin(1e-12));
    CHECK(std::stod(f[1]) == Approx((k + 1) * 0.002).epsilon(1e-5));
    CHECK(f[1] == f[2]);
    CHECK(f[3] == "2");
    CHECK(f[4] == "0");
  }
}

TEST_CASE("run: every output names its fbchart version, chart files with SHA-256, parameters, status", "[cli]") {
  TempDir dir;
  const auto chart = dir.write("small.xml", kSmall);
  const auto out = dir.file("out");
  REQUIRE(run_fbchart("run '" + chart + "' --duration 5ms --set rate=3 --plot --out '" + out + "'").exit_code == 0);
  const auto head = lines_of(file_contents(out + "/trace.csv"));
  REQUIRE(head.size() > 5);
  CHECK(std::regex_match(head[0], std::regex("# fbchart [0-9]+\\.[0-9]+\\.[0-9]+")));
  CHECK(std::regex_match(head[1], std::regex("# chart: " + chart + " sha256:[0-9a-f]{64}")));
  CHECK(head[2] == "# set: rate=3");
  CHECK(head[3] == "# parameters: rate=3[rad/s]");
  CHECK(head[4] == "# status: complete");
  // The plot carries the same lines.
  const std::string svg = file_contents(out + "/plot.svg");
  CHECK_THAT(svg, Catch::Contains(head[1]) && Catch::Contains("# status: complete") && Catch::Contains("<polyline"));
}

TEST_CASE("run: the parameters line marks a parameter whose value reaches nothing", "[cli]") {
  // fig13's bench.Ts is the sub-chart's sampling="Ts": its groups run at the including chart's Ts, so
  // its own 1 ms is not what ran when the chart's Ts is 2 ms.
  TempDir dir;
  REQUIRE(run_fbchart("run charts/experiments/fig13.xml --set Ts=2ms --duration 10ms --out " + quoted(dir.file("o")))
              .exit_code == 0);
  std::string params;
  for (const auto& l : lines_of(file_contents(dir.file("o/trace.csv"))))
    if (l.rfind("# parameters: ", 0) == 0) params = l;
  INFO(params);
  CHECK_THAT(params, Catch::StartsWith("# parameters: Ts=0.002[s] bench.Ts=0.001[s](unread) bench.Jm=0.0112[kg·m²] "));
}

TEST_CASE("run: results are not overwritten without --force", "[cli]") {
  TempDir dir;
  const auto chart = dir.write("small.xml", kSmall);
  const auto out = dir.file("out");
  REQUIRE(run_fbchart("run '" + chart + "' --duration 5ms --out '" + out + "'").exit_code == 0);
  const std::string first = file_contents(out + "/trace.csv");
  const auto again = run_fbchart("run '" + chart + "' --duration 9ms --out '" + out + "'");
  CHECK(again.exit_code == 1);
  CHECK_THAT(again.err, Catch::Contains("trace.csv' already exists; pass --force to overwrite it"));
  CHECK(file_contents(out + "/trace.csv") == first);
  const auto forced = run_fbchart("run '" + chart + "' --duration 9ms --out '" + out + "' --force");
  CHECK(forced.exit_code == 0);
  CHECK(csv_lines(file_contents(out + "/trace.csv")).size() == 10);
  // Same input, same bytes out.
  const auto out2 = dir.file("out2");
  REQUIRE(run_fbchart("run '" + chart + "' --duration 9ms --out '" + out2 + "'").exit_code == 0);
  CHECK(file_contents(out2 + "/trace.csv") == file_contents(out + "/trace.csv"));
}

TEST_CASE("run: --set overrides a parameter, with units", "[cli]") {
  TempDir dir;
  const auto chart = dir.write("small.xml", kSmall);
  const auto out = dir.file("out");
  const auto r = run_fbchart("run '" + chart + "' --duration 10ms --set rate=60rpm --out '" + out + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto csv = csv_lines(file_contents(out + "/trace.csv"));
  // 60 rpm = 2π rad/s; 10 executions of 1 ms.
  CHECK(std::stod(split_at(csv.back(), ',')[1]) == Approx(10 * 0.001 * 6.283185307).epsilon(1e-5));
  const auto bad = run_fbchart("run '" + chart + "' --set rte=1 --out '" + out + "' --force");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("error: --set rte: the chart has no parameter 'rte'; did you mean "
                                      "'rate'?"));
}

TEST_CASE("run, sweep: --set or --vary of a parameter nothing reads is an error, exit 2", "[cli][reads]") {
  TempDir dir;
  const auto chart = dir.write("idle.xml", R"(<chart name="idle" baseClock="250us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters>
    <param name="rate" value="2" unit="rad/s"/>
    <param name="idle" value="1"/>
  </parameters>
  <interface><output name="w" unit="rad/s" from="ramp.Y"/></interface>
  <blocks>
    <block type="INT" name="ramp"><pin name="X" param="rate"/><pin name="TI" value="1s"/></block>
  </blocks>
</chart>
)");
  const auto out = dir.file("out");
  // The declaration is a warning; the run goes on.
  auto r = run_fbchart("run '" + chart + "' --duration 10ms --out '" + out + "'");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains(chart + ":5:5: warning: <param> 'idle': nothing reads it"));
  r = run_fbchart("run '" + chart + "' --duration 10ms --set idle=3 --out '" + out + "' --force");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("error: --set idle: parameter 'idle' changes nothing: nothing reads "
                                    "it (declared at " +
                                    chart + ":5:5)"));
  r = run_fbchart("sweep '" + chart + "' --duration 10ms --vary idle=1,2 --out '" + dir.file("sw") + "'");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("error: --vary idle: parameter 'idle' changes nothing: nothing reads it "
                                    "(declared at " +
                                    chart + ":5:5)"));
  CHECK_FALSE(fs::exists(dir.file("sw") + "/sweep.csv"));
  // A sub-chart's sampling parameter: its groups run at the including chart's time.
  r = run_fbchart("run charts/experiments/fig06.xml --set bench.Ts=2ms --out '" + out + "' --force");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("parameter 'bench.Ts' changes nothing: it sets the sampling time of runtime "
                                    "group 2 of sub-chart 'bench'"));
}

TEST_CASE("sweep: the bench's inertia and friction reach its mechanics", "[cli][reads][deml]") {
  TempDir dir;
  const auto r = run_fbchart(
      "sweep charts/experiments/fig06.xml --duration 300ms --vary bench.Tf=0,1.2 --vary "
      "bench.Jm=0.0112,0.0224 --out '" +
      dir.file("sw") + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto rows = csv_lines(file_contents(dir.file("sw") + "/sweep.csv"));
  REQUIRE(rows.size() == 5);
  std::set<std::string> figures;  // every column after the variant and the two parameters
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const auto f = split_at(rows[k], ',');
    std::string rest;
    for (std::size_t c = 3; c < f.size(); ++c) rest += f[c] + ",";
    figures.insert(rest);
  }
  CHECK(figures.size() == 4);  // four variants, four different runs
}

TEST_CASE("run: bad arguments are reported with what would be right", "[cli]") {
  TempDir dir;
  const auto chart = dir.write("small.xml", kSmall);
  const auto out = dir.file("out");
  auto r = run_fbchart("run '" + chart + "' --trace ramp.YY --out '" + out + "'");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--trace ramp.YY: no such signal in chart 'small'; did you mean 'ramp.Y'?"));
  CHECK_FALSE(fs::exists(out + "/trace.csv"));
  r = run_fbchart("run '" + chart + "' --duration 2 --out '" + out + "'");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--duration 2: '2' has no unit"));
  r = run_fbchart("run '" + chart + "' --duration 1.1ms --out '" + out + "'");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("not a whole number of base-clock ticks (250 µs)"));
  r = run_fbchart("run '" + chart + "' --duration 2000000s --sample 250us --out '" + out + "'");
  CHECK(r.exit_code == 2);
  // 8e9 rows of about 24 bytes: over the 100 GB a trace may take.
  CHECK_THAT(r.err, Catch::Contains("error: the trace would take about 192.0 GB on disk (8000000000 rows x 1 signal(s)); "
                                    "more than 100 GB is surely not wanted"));
  r = run_fbchart("run");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("chart is required"));
}

TEST_CASE("blocks: list, describe one, unknown type", "[cli]") {
  auto r = run_fbchart("blocks");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("INT ") && Catch::Contains("Integrator with limits and setting"));
  CHECK_THAT(r.out, !Catch::Contains("TEST_PROBE"));  // test-only blocks live in the test binary alone
  r = run_fbchart("blocks INT");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("TI") && Catch::Contains("algorithm:") && Catch::Contains("TI >= TA"));
  // how native code runs it: a free block inlined from its header, a drive model called
  CHECK_THAT(r.out, Catch::Contains("native code (--native): inlined, from blocks/int.hpp"));
  CHECK_THAT(run_fbchart("blocks S120_SERVO").out,
             Catch::Contains("native code (--native): called through its step, as the interpreter calls it"));
  r = run_fbchart("blocks INTX");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("no block type 'INTX'; nearest: 'INT'"));
}

TEST_CASE("docs/blocks.md is the registry's reference, regenerated", "[cli][docs]") {
  const auto r = run_fbchart("blocks --markdown");
  REQUIRE(r.exit_code == 0);
  INFO("docs/blocks.md is stale: run ./build/fbchart blocks --markdown > docs/blocks.md");
  CHECK(file_contents(source_dir() + "/docs/blocks.md") == r.out);
}

TEST_CASE("every shipped chart checks clean and validates against docs/chart.xsd", "[cli][docs]") {
  const bool have_xmllint = std::system("command -v xmllint >/dev/null 2>&1") == 0;
  if (!have_xmllint) WARN("xmllint not installed: schema validation skipped (apt-get install libxml2-utils)");
  for (const auto& e : fs::recursive_directory_iterator(source_dir() + "/charts")) {
    if (e.path().extension() != ".xml") continue;
    const std::string rel = fs::relative(e.path(), source_dir()).string();
    DYNAMIC_SECTION(rel) {
      const auto r = run_fbchart("check --strict '" + rel + "'");
      INFO(r.err);
      CHECK(r.exit_code == 0);
      if (have_xmllint) {
        const std::string cmd = "xmllint --noout --schema '" + source_dir() + "/docs/chart.xsd' '" +
                                e.path().string() + "' >/dev/null 2>&1";
        CHECK(std::system(cmd.c_str()) == 0);
      }
    }
  }
}

TEST_CASE("the main job of `make demo` runs and shows emulation working", "[cli][docs]") {
  // The demo recipe's fbchart command, taken from the Makefile so the two cannot drift apart.
  const std::string makefile = file_contents(source_dir() + "/Makefile");
  std::string command;
  bool in_demo = false;
  for (const auto& l : lines_of(makefile)) {
    if (l.rfind("demo:", 0) == 0) in_demo = true;
    else if (in_demo && l.rfind("\t./$(BUILD)/fbchart ", 0) == 0) command = l.substr(std::string("\t./$(BUILD)/fbchart ").size());
    else if (in_demo && !l.empty() && l[0] != '\t') in_demo = false;
  }
  REQUIRE_FALSE(command.empty());
  TempDir dir;
  command = std::regex_replace(command, std::regex("\\$\\(DEMO_OUT\\)"), "'" + dir.file("demo") + "'");
  const auto r = run_fbchart(command);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto csv = csv_lines(file_contents(dir.file("demo") + "/trace.csv"));
  REQUIRE(csv[0] == "time [s],n_set [rpm],n_r [rpm],n_em [rpm],T_dut [N·m],T_dyno [N·m],saturated");
  CHECK(csv.size() == 6001);  // 6 s sampled every 1 ms, and the header
  // The summary says emulation works: the bench follows the emulated pendulum within a few rpm.
  std::map<std::string, double> fig;
  for (const auto& l : csv_lines(file_contents(dir.file("demo") + "/summary.csv"))) {
    const auto f = split_at(l, ',');
    if (f.size() >= 2 && f[0] != "figure") fig[f[0]] = std::stod(f[1]);
  }
  CHECK(fig.at("chart_error_max") < 5.0);
  CHECK(fig.at("saturation_time") == 0);
  CHECK(fig.at("dut_torque_peak") > 3.0);  // the pendulum's gravity torque alone is m·g·l = 3.09 N·m
  CHECK_THAT(file_contents(dir.file("demo") + "/plot.svg"), Catch::Contains("emulated ωem"));
  CHECK_THAT(r.out, Catch::Contains("chart_error_max"));
}

TEST_CASE("run: an experiment's summary is computed at the base clock, whatever --sample is", "[cli][deml]") {
  TempDir dir;
  auto summary = [&](const std::string& sample) {
    const auto out = dir.file("s" + sample);
    const auto r = run_fbchart("run charts/experiments/fig06.xml --sample " + sample + " --out '" + out + "'");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    return csv_lines(file_contents(out + "/summary.csv"));
  };
  const auto fine = summary("125us"), coarse = summary("5ms");
  CHECK(fine == summary("1ms"));
  CHECK(fine == coarse);
  REQUIRE(fine.size() > 5);
  CHECK_THAT(fine[1], Catch::StartsWith("chart_error_max,"));
}

TEST_CASE("plot: redraws an experiment's plot from its trace, byte for byte", "[cli]") {
  TempDir dir;
  const auto out = dir.file("f07");
  REQUIRE(run_fbchart("run charts/experiments/fig07.xml --duration 2s --out '" + out + "'").exit_code == 0);
  const std::string first = file_contents(out + "/plot.svg");
  auto r = run_fbchart("plot '" + out + "/trace.csv'");
  CHECK(r.exit_code == 1);  // exists
  CHECK_THAT(r.err, Catch::Contains("plot.svg' already exists; pass --force"));
  r = run_fbchart("plot '" + out + "/trace.csv' -o '" + dir.file("again.svg") + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("experiment panels"));
  const std::string again = file_contents(dir.file("again.svg"));
  // Same panels and data; only the subtitle (which names the source) may differ.
  CHECK_THAT(again, Catch::Contains("Speed, detail 1.3 ... 1.8 s") && Catch::Contains("emulated ωem"));
  CHECK(std::count(again.begin(), again.end(), '\n') == std::count(first.begin(), first.end(), '\n'));
  dir.write("bad.csv", "time [s],a\n0,1\n0.1,x\n");
  r = run_fbchart("plot '" + dir.file("bad.csv") + "'");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("bad.csv:3:5: error: field 2 ('a') 'x' is not a number"));
  // NaN, infinities and values whose differences overflow a double: refused at their place.
  for (const char* v : {"nan", "inf", "-1e308"}) {
    INFO(v);
    dir.write("huge.csv", std::string("time [s],a\n0,1e308\n0.1,") + v + "\n");
    r = run_fbchart("plot '" + dir.file("huge.csv") + "' -o '" + dir.file("huge.svg") + "'");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("huge.csv:2:3: error: field 2 ('a') 1e308 is beyond ±1e+300"));
    CHECK(!std::filesystem::exists(dir.file("huge.svg")));
  }
}

TEST_CASE("twin: the DUT on the dynamometer against the DUT on the real pendulum", "[cli][deml]") {
  TempDir dir;
  auto figures = [&](const std::string& extra, const std::string& name) {
    const auto r = run_fbchart("twin charts/experiments/fig13.xml " + extra + " --out '" + dir.file(name) + "'");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    std::map<std::string, double> fig;
    for (const auto& l : csv_lines(file_contents(dir.file(name) + "/twin_summary.csv"))) {
      const auto f = split_at(l, ',');
      if (f.size() >= 2 && f[0] != "figure") fig[f[0]] = std::stod(f[1]);
    }
    const std::string svg = file_contents(dir.file(name) + "/twin.svg");
    CHECK_THAT(svg, Catch::Contains("real load"));
    // Beside the overlays, a panel of each difference, titled with the figures of twin_summary.csv.
    CHECK_THAT(svg, Catch::Contains(fmt::format("DUT speed difference: dynamometer − real load (max {:.4g} rpm, RMS "
                                                "{:.4g} rpm)",
                                                fig.at("speed_difference_max"), fig.at("speed_difference_rms"))));
    CHECK_THAT(svg, Catch::Contains(fmt::format("DUT torque difference: dynamometer − real load (max {:.4g} N·m, "
                                                "RMS {:.4g} N·m)",
                                                fig.at("torque_difference_max"), fig.at("torque_difference_rms"))));
    return fig;
  };
  const auto good = figures("", "good");
  CHECK(good.at("speed_difference_max") < 5.0);   // rpm, with 300 rpm and ±50 rpm pendulum swings
  CHECK(good.at("torque_difference_max") < 0.5);  // N·m, against peaks of 8 N·m
  // A detuned estimator (a 10x slower feedback gain) emulates worse: the comparison sees it.
  const auto slow = figures("--set bench.dyn.k=5", "slow");
  CHECK(slow.at("speed_difference_rms") > 2 * good.at("speed_difference_rms"));
  const auto r = run_fbchart("twin charts/experiments/fig07.xml --out '" + dir.file("none") + "'");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("its <experiment> names no real counterpart"));
  // A --set the real-load chart has no parameter for cannot reach its run: each one says so.
  const auto kp = run_fbchart("run charts/experiments/fig13.xml --set bench.Kp=0.4 --set bench.dyn.k=5 --duration 10ms "
                              "--out '" + dir.file("kp") + "'");
  INFO(kp.err);
  CHECK(kp.exit_code == 0);
  for (const char* name : {"bench.Kp=0.4", "bench.dyn.k=5"})
    CHECK_THAT(kp.err, Catch::Contains(fmt::format("note: --set {}: the real-load chart "
                                                   "charts/experiments/real/fig13.xml has no parameter",
                                                   name)));
}

TEST_CASE("run, twin and check: a real-load chart that is missing or broken is an error at real=", "[cli]") {
  TempDir dir;
  const std::string chart = R"(<chart name="twinned" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface><output name="w" from="i.Y"/><output name="t" from="c.Y"/></interface>
  <blocks>
    <block type="ADD" name="c" group="1"><pin name="X1" value="0.5"/></block>
    <block type="INT" name="i" group="1"><pin name="X" from="c.Y"/></block>
  </blocks>
  <experiment duration="10ms" speedActual="w" torqueDut="t" real="twin.xml"/>
</chart>
)";
  const std::string path = dir.write("twinned.xml", chart);
  // Missing: check finds it, as run would, at the attribute.
  for (const char* cmd : {"check", "run", "twin"}) {
    const auto r = run_fbchart(std::string(cmd) + " " + quoted(path) +
                               (std::string(cmd) == "check" ? "" : " --out " + quoted(dir.file(std::string("o_") + cmd))));
    INFO(cmd << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(path + ":8:61: error: <experiment>: real=\"twin.xml\": cannot read chart file"));
    CHECK_FALSE(std::filesystem::exists(dir.file(std::string("o_") + cmd)));
  }
  // There but broken: its own error, then a note pointing back at real=.
  dir.write("twin.xml", R"(<chart name="twin" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks><block type="NOPE" name="x" group="1"/></blocks>
</chart>
)");
  for (const char* cmd : {"check", "run"}) {
    const auto r = run_fbchart(std::string(cmd) + " " + quoted(path) +
                               (std::string(cmd) == "check" ? "" : " --out " + quoted(dir.file("broken"))));
    INFO(cmd << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("twin.xml:3:18: error:"));
    CHECK_THAT(r.err, Catch::Contains(path + ":8:61: note: in the real-load chart named here"));
    CHECK_FALSE(std::filesystem::exists(dir.file("broken")));
  }
  // Whole again: all three go on.
  dir.write("twin.xml", chart);
  CHECK(run_fbchart("check " + quoted(path)).exit_code == 0);
}

TEST_CASE("run: a diverging plant stops the run, names block, signal and time, keeps the trace marked incomplete",
          "[cli]") {
  TempDir dir;
  // 10 N·m on 0.01 kg·m²: 1000 rad/s²; the execution at t = 9 ms integrates to 10 ms and reaches the
  // 10 rad/s speed bound.
  const auto chart = dir.write("runaway.xml", R"(<chart name="runaway" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="MECH_RIGID" name="shaft">
      <pin name="T_M" value="10"/><pin name="J" value="0.01"/><pin name="B" value="0"/><pin name="W_MAX" value="10"/>
    </block>
  </blocks>
</chart>)");
  const auto out = dir.file("out");
  const auto r = run_fbchart("run '" + chart + "' --duration 1s --trace shaft.OMEGA --out '" + out + "'");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("error: numeric fault at t = 0.009 s: shaft.FAULT (MECH_RIGID) is set"));
  const std::string csv = file_contents(out + "/trace.csv");
  CHECK_THAT(csv, Catch::Contains("# status: incomplete: numeric fault at t = 0.009 s"));
  const auto rows = csv_lines(csv);
  CHECK(rows.size() == 11);  // header and t = 0 ... 9 ms: the trace up to the fault
}
