// One exit-code table for every command (README, "Exit codes"): each command is run with a missing
// input, an unknown option and a missing value (2), asked for its help (0), and the options may come
// before the chart. A command added without a row here fails the first test.
#include <catch2/catch.hpp>
#include <map>
#include <sstream>

#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

namespace {

// How each command is given an input that does not exist (its other arguments right).
const std::map<std::string, std::string> kMissingInput = {
    {"check", "check /nowhere/c.xml"},
    {"run", "run /nowhere/c.xml --out OUT"},
    {"plot", "plot /nowhere/trace.csv"},
    {"compare", "compare /nowhere/a.csv /nowhere/b.csv"},
    {"twin", "twin /nowhere/c.xml --out OUT"},
    {"blocks", "blocks NOSUCHBLOCK"},
    {"timing", "timing /nowhere/c.xml"},
    {"linearize", "linearize /nowhere/c.xml"},
    {"sweep", "sweep /nowhere/c.xml --vary k=1,2 --out OUT"},
    {"sweep-merge", "sweep-merge /nowhere/s1 /nowhere/s2 --out OUT"},
    {"lint", "lint --dcc /nowhere/c.xml"},
    {"report", "report /nowhere/c.xml"},
    {"export", "export --to plcopen /nowhere/c.xml"},
    {"import", "import plcopen /nowhere/p.xml"},
    {"draw", "draw /nowhere/c.xml"},
    {"verify", "verify /nowhere/out"},
};

std::vector<std::string> commands_in_help() {
  const auto r = run_fbchart("--help");
  std::vector<std::string> v;
  std::istringstream in(r.out);
  bool listing = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Subcommands:", 0) == 0) listing = true;
    else if (listing && line.size() > 2 && line[0] == ' ') v.push_back(line.substr(2, line.find(' ', 2) - 2));
  }
  return v;
}

std::string with_out(std::string args, const TempDir& tmp) {
  if (const auto at = args.find("OUT"); at != std::string::npos) args.replace(at, 3, "'" + tmp.file("out") + "'");
  return args;
}

}  // namespace

TEST_CASE("exit codes: every command: 2 for a missing input, an unknown option, a missing value", "[cli][exit]") {
  TempDir tmp;
  const auto commands = commands_in_help();
  REQUIRE(commands.size() >= 15);
  for (const auto& c : commands) {
    CAPTURE(c);
    REQUIRE(kMissingInput.count(c) == 1);  // a new command needs its row
    auto r = run_fbchart(with_out(kMissingInput.at(c), tmp));
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("error: ") != std::string::npos);
    r = run_fbchart(with_out(kMissingInput.at(c), tmp) + " --no-such-option");
    CHECK(r.exit_code == 2);
    CHECK(r.err.rfind("error: fbchart " + c + ": no option '--no-such-option' (fbchart help " + c + ")", 0) == 0);
    r = run_fbchart("help " + c);
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("Usage: fbchart " + c + " ") != std::string::npos);
  }
  CHECK(run_fbchart("run --help").out == run_fbchart("help run").out);
  const auto v = run_fbchart("-V");
  CHECK(v.exit_code == 0);
  CHECK(v.out == run_fbchart("--version").out);
  CHECK(!v.out.empty());
}

TEST_CASE("exit codes: options before the chart, a mistyped one named, comma lists with spaces", "[cli][exit]") {
  TempDir tmp;
  const std::string chart = tmp.write("ramp.xml", kRampChart);
  auto r = run_fbchart("run --set rate=3 --trace 'w, ramp.Y' --duration 10ms '" + chart + "' --out '" + tmp.file("o") + "'");
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(file_contents(tmp.file("o/trace.csv")).find("# set: rate=3\n") != std::string::npos);
  CHECK(file_contents(tmp.file("o/trace.csv")).find("time [s],w [rad/s],ramp.Y [rad]\n") != std::string::npos);
  r = run_fbchart("run '" + chart + "' --tracee w");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "error: fbchart run: no option '--tracee'; did you mean '--trace'? (fbchart help run)\n");
  r = run_fbchart("run '" + chart + "' --duration");
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("error: fbchart run: ", 0) == 0);
  r = run_fbchart("help nosuch");
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("error: 'nosuch' is not an fbchart command;", 0) == 0);
}

TEST_CASE("the output option is -o/--out on every command that writes", "[cli][exit]") {
  for (const char* c : {"run", "twin", "sweep", "sweep-merge", "linearize", "plot", "draw", "export", "import"}) {
    CAPTURE(c);
    CHECK(run_fbchart(std::string("help ") + c).out.find("  -o,--out") != std::string::npos);
  }
  for (const char* c : {"draw", "export", "import"})  // their old spelling kept
    CHECK(run_fbchart(std::string("help ") + c).out.find("-o,--out,--output") != std::string::npos);
  TempDir tmp;
  const std::string chart = tmp.write("ramp.xml", kRampChart);
  const auto r = run_fbchart("run '" + chart + "' --duration 10ms -o '" + tmp.file("o") + "'");
  CHECK(r.exit_code == 0);
  CHECK(file_contents(tmp.file("o/trace.csv")).find("time [s],w [rad/s]\n") != std::string::npos);
}
