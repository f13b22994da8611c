// fbchart sweep --variants FILE.csv (issue 33): one variant per row, any parameters, with the
// figures a --set of the row gives, and the grid's identity, shards, merge and resume.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "runtime/sim/sweep_variants.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

namespace {

// A PT1 of a step of `w` with time constant T, run 0.2 s: final(y) = w·(1 − (1 − TA/T)^200) in its
// discrete form (y += (w − y)·TA/T at TA = 1 ms).
const char* kLag = R"(<chart name="lag" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters>
    <param name="w" value="1" unit="rad/s"/>
    <param name="T" value="50ms" unit="ms"/>
  </parameters>
  <interface><output name="y" from="lag.Y"/></interface>
  <blocks><block type="PT1" name="lag"><pin name="X" param="w"/><pin name="T" param="T"/></block></blocks>
</chart>
)";

std::vector<std::vector<std::string>> rows_of_table(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  for (const auto& line : csv_lines(csv))
    if (!line.empty() && line[0] != '#') rows.push_back(split_at(line, ','));
  return rows;
}

double lag_final(double w, double T_s) { return w * (1 - std::pow(1 - 0.001 / T_s, 200)); }

}  // namespace

TEST_CASE("sweep --variants: one variant a row, units in the header and in cells, figures as --set gives",
          "[sweep][cli][issue33]") {
  TempDir dir;
  const std::string chart = dir.write("lag.xml", kLag);
  // Rows in no grid's order, a value repeated, units on the column and on one cell.
  const std::string table = dir.write("mc.csv", "# a designed experiment\nT [ms],w\n20,1\n50,2rpm\n20,0.5\n0.1s,3\n");
  const auto r = run_fbchart("sweep " + quoted(chart) + " --variants " + quoted(table) + " --duration 0.2s --metric "
                             "final:y --out " + quoted(dir.file("o")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("swept chart 'lag': 4 variant(s) of 200 ms simulated each"));
  const std::string csv = file_contents(dir.file("o/sweep.csv"));
  CHECK_THAT(csv, Catch::Contains("# sweep variants: 4 row(s) of 2, sha256:"));
  const auto rows = rows_of_table(csv);
  REQUIRE(rows.size() == 5);
  CHECK(rows[0] == std::vector<std::string>{"variant", "T [ms]", "w [rad/s]", "final(y) [rad/s]", "complete"});
  const double w_rpm = 2 * 2 * std::acos(-1.0) / 60;  // 2 rpm in rad/s
  const std::vector<std::pair<double, double>> expect = {{0.02, 1}, {0.05, w_rpm}, {0.02, 0.5}, {0.1, 3}};
  for (std::size_t k = 0; k < expect.size(); ++k) {
    INFO("variant " << k);
    CHECK(rows[k + 1][0] == std::to_string(k));
    CHECK(std::stod(rows[k + 1][1]) == Approx(expect[k].first * 1000).epsilon(1e-6));
    CHECK(std::stod(rows[k + 1][2]) == Approx(expect[k].second).epsilon(1e-6));
    // REAL (float32) arithmetic over 200 steps: within 1e-5 relative of the double closed form.
    CHECK(std::stod(rows[k + 1][3]) == Approx(lag_final(expect[k].second, expect[k].first)).epsilon(1e-5));
  }
  // The same row as a --set: the same figure, to the digit.
  const auto one = run_fbchart("sweep " + quoted(chart) + " --vary T=0.1s --set w=3 --duration 0.2s --metric final:y "
                               "--out " + quoted(dir.file("one")));
  REQUIRE(one.exit_code == 0);
  CHECK(rows_of_table(file_contents(dir.file("one/sweep.csv")))[1][2] == rows[4][3]);
  // A table is a cloud of points: dots, no line through them.
  const std::string svg = file_contents(dir.file("o/sweep.svg"));
  CHECK_THAT(svg, Catch::Contains("<circle"));
  CHECK_THAT(svg, !Catch::Contains("<polyline"));
}

TEST_CASE("sweep --variants: shards merge into the single run's table, a stop resumes, an edited table is another sweep",
          "[sweep][cli][issue33]") {
  TempDir dir;
  const std::string chart = dir.write("lag.xml", kLag);
  std::string rows = "T,w\n";
  for (int k = 0; k < 7; ++k) rows += fmt::format("{}ms,{}\n", 10 + 7 * k, 0.25 * (k + 1));
  const std::string table = dir.write("v.csv", rows);
  const std::string common = "sweep " + quoted(chart) + " --variants " + quoted(table) + " --duration 0.2s ";
  auto r = run_fbchart(common + "--out " + quoted(dir.file("all")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::string shards;
  for (int i = 1; i <= 3; ++i) {
    const std::string out = dir.file(fmt::format("s{}", i));
    r = run_fbchart(common + fmt::format("--shard {}/3 --out ", i) + quoted(out));
    REQUIRE(r.exit_code == 0);
    shards += " " + quoted(out);
  }
  r = run_fbchart("sweep-merge" + shards + " --out " + quoted(dir.file("merged")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(file_contents(dir.file("merged/sweep.csv")) == file_contents(dir.file("all/sweep.csv")));
  CHECK(file_contents(dir.file("merged/sweep.svg")) == file_contents(dir.file("all/sweep.svg")));

  // A journal of three finished rows, as a stop leaves it, resumes to the same table.
  const std::string full = file_contents(dir.file("all/sweep.csv"));
  std::string journal;
  int data = 0;
  std::istringstream lines(full);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty() && line[0] != '#' && data++ > 3) break;
    journal += line + "\n";
    if (line.rfind("# sweep figures:", 0) == 0)
      journal += "# partial: the rows of the variants finished so far; the same command with --resume completes the "
                 "sweep\n";
  }
  std::filesystem::create_directories(dir.file("stopped"));
  std::ofstream(dir.file("stopped/sweep.partial.csv")) << journal;
  r = run_fbchart(common + "--resume --out " + quoted(dir.file("stopped")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("(3 of them finished before"));
  CHECK(file_contents(dir.file("stopped/sweep.csv")) == full);

  // The same path with other rows is another sweep: its resume is refused, naming the table's line.
  std::ofstream(dir.file("stopped/sweep.partial.csv")) << journal;
  dir.write("v.csv", rows + "80ms,9\n");
  r = run_fbchart(common + "--resume --out " + quoted(dir.file("stopped")));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("is of another sweep") && Catch::Contains("sweep variants: 8 row(s)"));
}

TEST_CASE("sweep --variants: a bad table is an error at its line and column, before anything runs",
          "[sweep][cli][issue33]") {
  TempDir dir;
  const std::string chart = dir.write("lag.xml", kLag);
  const auto fails = [&](const std::string& name, const std::string& text) {
    const std::string path = dir.write(name, text);
    const auto r = run_fbchart("sweep " + quoted(chart) + " --variants " + quoted(path) + " --out " +
                               quoted(dir.file("o_" + name)));
    CHECK(r.exit_code == 2);
    CHECK_FALSE(std::filesystem::exists(dir.file("o_" + name)));
    return r.err;
  };
  CHECK_THAT(fails("empty_cell.csv", "T,w\n10ms,1\n20ms,\n"),
             Catch::Contains("empty_cell.csv:3:6: error: no value for 'w'; every row gives every parameter"));
  CHECK_THAT(fails("twice.csv", "T,w,T\n10ms,1,2ms\n"), Catch::Contains("twice.csv:1:5: error: parameter 'T' has two columns"));
  CHECK_THAT(fails("unit.csv", "T [mss],w\n10,1\n"), Catch::Contains("unit.csv:1:1: error: unknown unit 'mss' in column 'T'"));
  CHECK_THAT(fails("number.csv", "T,w\n10ms,one\n"), Catch::Contains("number.csv:2:6: error: 'one' for 'w': 'one' is not a number"));
  CHECK_THAT(fails("rows.csv", "T,w\n"), Catch::Contains("rows.csv: error: no variants"));
  CHECK_THAT(fails("width.csv", "T,w\n10ms,1,3\n"), Catch::Contains("width.csv:2: error: 3 fields, the header has 2"));
  CHECK_THAT(fails("param.csv", "T,wx\n10ms,1\n"),
             Catch::Contains("--variants " + dir.file("param.csv") + ": column wx: chart 'lag' has no parameter 'wx'; did you mean 'w'?"));
  // A value the chart refuses is named with its row's value, as --vary names it.
  CHECK_THAT(fails("range.csv", "T,w\n10ms,1\n-5ms,1\n"), Catch::Contains("column T=-5ms:"));
  // --vary and --variants together, and a FIFO (never a hang).
  auto r = run_fbchart("sweep " + quoted(chart) + " --variants x.csv --vary T=1ms,2ms --out " + quoted(dir.file("b")));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("--vary and --variants both give the variants; give one of them"));
  const std::string fifo = dir.file("fifo.csv");
  REQUIRE(std::system(("mkfifo " + quoted(fifo)).c_str()) == 0);
  r = run_fbchart("sweep " + quoted(chart) + " --variants " + quoted(fifo) + " --out " + quoted(dir.file("f")));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("is not a regular file"));
}

TEST_CASE("variant plans: a table's indices are its rows, a grid's the nested loops", "[sweep][issue33]") {
  std::string why;
  const auto grid = grid_plan({"a=1,2", "b=10,20,30"}, &why);
  REQUIRE(grid);
  CHECK(grid->count == 6);
  CHECK(grid->indices(4) == std::vector<std::size_t>{1, 1});
  CHECK(grid->identity.empty());
  CHECK_FALSE(grid_plan({"a=1", "a=2"}, &why));
  CHECK(why == "--vary a is given twice; put all its values in one list");
}
