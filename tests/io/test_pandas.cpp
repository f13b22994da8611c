// The one-line pandas read the README shows, done with Debian's python3-pandas on a trace fbchart
// wrote: the same columns, rows and values as fbchart's own reader finds (issue 17).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <sstream>

#include "runtime/io/trace_table.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

TEST_CASE("pandas reads trace.csv with the README's one line", "[pandas][cli]") {
  // Debian's interpreter, where python3-pandas installs (a python3 first on PATH may be another).
  if (std::system("/usr/bin/python3 -c 'import pandas' >/dev/null 2>&1") != 0) {
    FAIL("python3-pandas is not installed: make setup installs it (apt-get install python3-pandas)");
  }
  TempDir tmp;
  const std::string chart = tmp.write("ramp.xml", kRampChart);
  REQUIRE(run_fbchart("run '" + chart + "' --trace w,ramp.QU --duration 50ms --out '" + tmp.file("out") + "'")
              .exit_code == 0);
  const std::string path = tmp.file("out/trace.csv");
  const std::string script = tmp.write("read.py", R"(import sys
import pandas as pd
t = pd.read_csv(sys.argv[1], comment="#")
print("|".join(t.columns))
print(t.shape[0])
for row in t.itertuples(index=False):
    print(" ".join(repr(float(v)) for v in row))
)");
  const auto r = run_command("/usr/bin/python3 '" + script + "' '" + path + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::string why;
  const auto table = read_trace_csv(file_contents(path), path, &why);
  REQUIRE(table);
  std::istringstream in(r.out);
  std::string columns, rows;
  std::getline(in, columns);
  std::getline(in, rows);
  CHECK(columns == "time [s]|w [rad/s]|ramp.QU");
  REQUIRE(std::stoul(rows) == table->time.size());
  CHECK(table->time.size() == 50);
  for (std::size_t k = 0; k < table->time.size(); ++k) {
    double t = 0, w = 0, qu = 0;
    in >> t >> w >> qu;
    CHECK(t == Approx(table->time[k]).epsilon(1e-15));
    CHECK(w == table->columns[0][k]);  // the same decimal text, the same double
    CHECK(qu == table->columns[1][k]);
  }
}
