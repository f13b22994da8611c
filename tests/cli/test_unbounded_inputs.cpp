// Issue 37, item 4: a FIFO or a device named as an input made --inputs, compare, import, plot and
// report --docs block forever or read /dev/zero until memory ran out. Every input read whole is
// a regular file of a bounded size (runtime/io/input_file.hpp), refused otherwise at once.
#include <catch2/catch.hpp>

#include <sys/stat.h>

#include <string>

#include "tests/support/chart_fixture.hpp"

using namespace fbc::testing;

TEST_CASE("inputs read whole: a FIFO or /dev/zero is refused at once, by every command that reads one",
          "[cli][issue37]") {
  TempDir dir;
  const std::string fifo = dir.file("pipe");
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  const std::string chart = quoted(source_dir() + "/charts/deml/deml.xml");
  for (const std::string& input : {fifo, std::string("/dev/zero")}) {
    INFO(input);
    const std::string in = quoted(input);
    struct Case {
      std::string command;
      int exit_code;
    };
    for (const Case& c : {Case{"run " + chart + " --duration 1ms --inputs " + in + " -o " + quoted(dir.file("o1")), 2},
                          Case{"compare " + in + " " + in + " -o " + quoted(dir.file("o2")), 2},
                          Case{"import plcopen " + in + " -o " + quoted(dir.file("o3.xml")), 2},
                          Case{"plot " + in + " -o " + quoted(dir.file("o4.svg")), 2},
                          Case{"report --docs " + in, 1}}) {
      INFO(c.command);
      const auto r = run_fbchart(c.command);
      CHECK(r.exit_code == c.exit_code);
      CHECK_THAT(r.err, Catch::Contains("'" + input + "' is not a regular file"));
    }
  }
}
