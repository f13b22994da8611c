// fbchart run --inputs, end to end as a user runs it: a recording replayed
// into a chart, byte for byte, interpolated, from a drive's export; every error
// with its message and exit code.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "tests/support/chart_fixture.hpp"
#include "tests/support/replay_charts.hpp"

using namespace fbc::testing;

namespace {

// The data lines of a CSV (no '#' lines), each split at commas.
std::vector<std::vector<std::string>> rows_of(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  for (std::string l; std::getline(in, l);) {
    if (l.rfind("#", 0) == 0) continue;
    auto& r = rows.emplace_back();
    std::string cell;
    std::istringstream cells(l);
    while (std::getline(cells, cell, ',')) r.push_back(cell);
  }
  return rows;
}


}  // namespace

TEST_CASE("run --inputs: the wrapper's trace of u replayed into the inner chart gives its trace, byte for byte",
          "[cli][replay]") {
  TempDir dir;
  const auto inner = dir.write("inner.xml", kReplayInner);
  const auto wrap = dir.write("wrap.xml", kReplayWrapper);
  auto r = run_fbchart("run " + quoted(wrap) + " --duration 0.3s --sample 250us --out " + quoted(dir.file("orig")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string rec = dir.file("orig/trace.csv");
  r = run_fbchart("run " + quoted(inner) + " --inputs " + quoted(rec) + " --sample 250us --trace u,y,f --out " +
                  quoted(dir.file("again")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // The recording's own outputs are no inputs of the inner chart: said, not silently dropped.
  CHECK_THAT(r.err, Catch::Contains("warning: column 'y' is a signal of chart 'inner' but not an interface input; "
                                    "not replayed"));
  // Its length is the recording's: 0.3 s.
  CHECK_THAT(r.out, Catch::Contains("ran 'inner' for 300 ms: 1200 ticks"));
  CHECK_THAT(r.out, Catch::Contains("inputs from " + rec + " (1200 samples, 0 ... 0.29975 s): u (hold)"));
  const std::string again = file_contents(dir.file("again/trace.csv"));
  CHECK_THAT(again, Catch::Contains("# inputs: " + rec + " sha256:"));
  CHECK(rows_of(again) == rows_of(file_contents(rec)));
}

TEST_CASE("run --inputs: linear interpolation, semicolons, decimal commas, ms and rpm", "[cli][replay]") {
  TempDir dir;
  const auto inner = dir.write("inner.xml", kReplayInner);
  // A drive's export: u = 60·i rpm at t = 2·i ms, i.e. 2π·i rad/s; decimal commas.
  std::string csv = "# exported from a drive trace\nTime [ms];u [rpm];n_act [rpm]\n";
  for (int i = 0; i <= 10; ++i) csv += std::to_string(2 * i) + ",0;" + std::to_string(60 * i) + ",0;1,5\n";
  const auto rec = dir.write("drive.csv", csv);
  auto r = run_fbchart("run " + quoted(inner) + " --inputs " + quoted(rec) +
                       " --inputs-interp linear --inputs-ignore-unknown --sample 250us --trace u --out " +
                       quoted(dir.file("lin")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("drive.csv:2:19: warning: column 'n_act' is not an interface input of chart "
                                    "'inner'") &&
                        Catch::Contains("; ignored (--inputs-ignore-unknown)"));
  CHECK_THAT(r.out, Catch::Contains("u (linear, from rpm)"));
  const auto rows = rows_of(file_contents(dir.file("lin/trace.csv")));
  REQUIRE(rows.size() == 1 + 88);  // 22 ms: the last sample at 20 ms held for one step
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const double t = std::stod(rows[k][0]);
    const double want = t < 0.020 ? 2 * std::numbers::pi * t / 0.002 : 20 * std::numbers::pi;  // closed form
    INFO("t = " << t);
    CHECK(std::stod(rows[k][1]) == Approx(want).epsilon(2e-7));
  }
}

TEST_CASE("run --inputs: --inputs-map drives an input from a column of another name", "[cli][replay]") {
  TempDir dir;
  const auto inner = dir.write("inner.xml", kReplayInner);
  const auto rec = dir.write("rec.csv", "time [s],r63 [rpm]\n0,60\n0.001,120\n");
  const auto r = run_fbchart("run " + quoted(inner) + " --inputs " + quoted(rec) + " --inputs-map u=r63 --trace u --out " +
                             quoted(dir.file("o")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK_THAT(r.out, Catch::Contains("): u (hold, column r63, from rpm)"));
  const auto rows = rows_of(file_contents(dir.file("o/trace.csv")));
  REQUIRE(rows.size() == 1 + 8);  // 2 ms
  CHECK(std::stod(rows[1][1]) == Approx(2 * std::numbers::pi).epsilon(1e-7));
  CHECK(std::stod(rows[8][1]) == Approx(4 * std::numbers::pi).epsilon(1e-7));
}

TEST_CASE("run --inputs: each error with file:line:column and exit code", "[cli][replay]") {
  TempDir dir;
  const auto inner = quoted(dir.write("inner.xml", kReplayInner));
  const auto run = [&](const std::string& csv, const std::string& more = "") {
    const auto rec = dir.write("rec.csv", csv);
    return run_fbchart("run " + inner + " --inputs " + quoted(rec) + " " + more + " --force --out " + quoted(dir.file("o")));
  };
  SECTION("a unit that does not convert") {
    const auto r = run("time [s],u [N·m]\n0,1\n0.001,2\n");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("rec.csv:1:10: error: column 'u' is in N·m, input 'u' of chart 'inner' in "
                                      "rad/s: "));
  }
  SECTION("an unknown column, with a did-you-mean") {
    const auto r = run("time [s],uu [rad/s]\n0,1\n0.001,2\n");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("rec.csv:1:10: error: column 'uu' is not an interface input of chart 'inner'; "
                                      "did you mean 'u'? (--inputs-ignore-unknown ignores such columns with a "
                                      "warning)"));
  }
  SECTION("no column for any input") {
    const auto r = run("time [s],y\n0,1\n0.001,2\n");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("rec.csv:1: error: no column is an interface input of chart 'inner'; its "
                                      "inputs are 'u'"));
  }
  SECTION("a gap, and --inputs-max-gap") {
    const std::string csv = "time [ms],u [rad/s]\n0,1\n1,2\n2,3\n5,4\n6,5\n";
    auto r = run(csv);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("rec.csv:5: error: a gap in the recording: 0.003 s from 0.002 s (line 4) to "
                                      "0.005 s, more than the 0.0015 s allowed (1.5 x its median step 0.001 s; "
                                      "--inputs-max-gap sets it)"));
    r = run(csv, "--inputs-max-gap 3ms");
    INFO(r.err);
    CHECK(r.exit_code == 0);
  }
  SECTION("time not increasing") {
    const auto r = run("time [s],u [rad/s]\n0,1\n0.001,2\n0.001,3\n");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("rec.csv:4:1: error: the time does not increase: 0.001 s after 0.001 s on line 3"));
  }
  SECTION("a recording that starts after 0") {
    const auto r = run("time [s],u [rad/s]\n0.5,1\n0.501,2\n");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("rec.csv:2: error: the recording starts at 0.5 s, after the run's start"));
  }
  SECTION("a recording that ends before 0") {
    const auto r = run("time [s],u [rad/s]\n-0.5,1\n-0.4,2\n");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("rec.csv:3: error: the recording ends at -0.3 s, before the run's start"));
  }
  SECTION("a run longer than the recording") {
    const auto r = run("time [s],u [rad/s]\n0,1\n0.001,2\n0.002,3\n", "--duration 10ms");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("error: the run lasts 10 ms, longer than the recording") &&
                          Catch::Contains("covers: 0 s ... 0.003 s (its last sample at 0.002 s held for one step); "
                                          "run at most 3 ms with --duration"));
  }
  SECTION("a field that is not a number") {
    const auto r = run("time [s],u [rad/s]\n0,1\n0.001,fast\n");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("rec.csv:3:7: error: field 2 ('u') 'fast' is not a number"));
  }
  SECTION("a value out of the input's range") {
    const auto r = run("time [s],u [rad/s]\n0,1\n0.001,1e39\n");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("rec.csv:3: error: column 'u': 1e+39 is not a value of input 'u' (REAL)"));
  }
  SECTION("no time column") {
    const auto r = run("u [rad/s],time [s]\n0,1\n");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("rec.csv:1:1: error: the first column must be the time"));
  }
  SECTION("--inputs-map to an input or from a column that does not exist") {
    auto r = run("time [s],n [rad/s]\n0,1\n0.001,2\n", "--inputs-map uu=n");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("rec.csv: error: --inputs-map uu=n: 'uu' is not an interface input of chart "
                                      "'inner'; did you mean 'u'?"));
    r = run("time [s],n [rad/s]\n0,1\n0.001,2\n", "--inputs-map u=m");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("rec.csv:1: error: --inputs-map u=m: no column 'm'; did you mean 'n'?"));
  }
  SECTION("one input in two recordings") {
    dir.write("other.csv", "time [s],u [rad/s]\n0,1\n0.001,2\n");
    const auto r = run("time [s],u [rad/s]\n0,1\n0.001,2\n", "--inputs " + quoted(dir.file("other.csv")));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("error: input 'u' is in two recordings: "));
  }
  SECTION("a file that cannot be read: a wrong input, exit 2 as for every command") {
    const auto r = run_fbchart("run " + inner + " --inputs " + quoted(dir.file("none.csv")) + " --out " + quoted(dir.file("o")));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("error: recording: cannot read"));
  }
}

TEST_CASE("run --inputs-map: a column drives one input, and an input it takes from its own column is said",
          "[cli][replay]") {
  TempDir dir;
  const auto chart = quoted(dir.write("two.xml", R"(<chart name="two" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface><input name="n"/><input name="x"/><output name="y" from="s.Y"/></interface>
  <blocks><block type="ADD" name="s" group="1"><pin name="X1" input="n"/><pin name="X2" input="x"/></block></blocks>
</chart>)"));
  const auto rec = quoted(dir.write("x.csv", "time [s],x\n0,1\n0.001,2\n0.002,3\n"));
  const auto run = [&](const std::string& map) {
    return run_fbchart("run " + chart + " --inputs " + rec + " --inputs-map " + map + " --duration 2ms --force --out " +
                       quoted(dir.file("o")));
  };
  auto r = run("n=x,x=x");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("x.csv: error: --inputs-map x=x: column 'x' is mapped to 'n' already; a column "
                                    "drives one input"));
  r = run("n=x,n=x");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--inputs-map n=x: input 'n' is mapped to column 'x' already"));
  // Mapped away, column x no longer drives input x: a warning says so, and the run goes on.
  r = run("n=x");
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("x.csv: warning: --inputs-map n=x: column 'x' now drives 'n', so input 'x' of the "
                                    "same name is not replayed from it"));
}

TEST_CASE("run: a recording's options without --inputs, and linearize --freq without --input, are errors",
          "[cli][replay]") {
  // Each shapes what a recording or an input does; alone it would do nothing, without a word.
  TempDir dir;
  for (const char* opt : {"--inputs-map a=b", "--inputs-interp linear", "--inputs-max-gap 2ms", "--inputs-ignore-unknown"}) {
    const auto r = run_fbchart(std::string("run charts/experiments/ideal_bench.xml --duration 1ms ") + opt + " --out " +
                               quoted(dir.file("o")));
    INFO(opt << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("requires --inputs"));
    CHECK_FALSE(std::filesystem::exists(dir.file("o")));
  }
  const auto l = run_fbchart("linearize charts/experiments/ideal_bench.xml --at 2s --freq 10Hz");
  CHECK(l.exit_code == 2);
  CHECK_THAT(l.err, Catch::Contains("--freq requires --input"));
}
