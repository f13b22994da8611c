// Texts from the user's world (paths, values) in fbchart's '#' lines and SVGs: escaped so that its
// own outputs stay well-formed and readable by fbchart itself (issue 16).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <pugixml.hpp>
#include <sstream>

#include "runtime/io/provenance.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

TEST_CASE("comment_safe: control characters escaped, safe text unchanged", "[provenance]") {
  CHECK(comment_safe("chart: /a/b.xml sha256:00") == "chart: /a/b.xml sha256:00");
  CHECK(comment_safe("a\nb\rc\td\x01" "e\x7F") == "a\\nb\\rc\\td\\x01e\\x7F");
  CHECK(comment_safe("N·m and --") == "N·m and --");                 // UTF-8 and dashes stay
  CHECK(comment_safe(comment_safe("x\ny")) == comment_safe("x\ny"));  // written again unchanged
  CHECK(comment_head({"one", "two\nthree"}) == "# one\n# two\\nthree\n");
  // U+0085, U+2028 and U+2029 end a line in C#: a path holding one ended the Openness script's
  // header comment, the rest of it compiled as code (issue 37, item 3).
  CHECK(comment_safe("a\u2028#warning x\u2029b\u0085c") == "a\\u2028#warning x\\u2029b\\u0085c");
}

TEST_CASE("openness export: a chart path with a newline or U+2028 stays inside the header comment", "[provenance][issue37]") {
  TempDir tmp;
  for (const std::string& name : {std::string("x\n#warning injected\n"), std::string("y\u2028#warning injected\u2029")}) {
    const std::string dir = tmp.file(name);
    std::filesystem::create_directory(dir);
    const std::string chart = dir + "/ramp.xml";
    { std::ofstream(chart) << kRampChart; }
    const std::string out = tmp.file("ramp.cs");
    std::filesystem::remove(out);
    const std::string list = tmp.write("args.txt", chart);
    // The path reaches fbchart as one argument, through a file (the shell keeps every byte).
    const auto r = run_fbchart("export --to openness \"$(cat " + quoted(list) + ")\" -o " + quoted(out));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const std::string cs = file_contents(out);
    std::istringstream lines(cs);
    for (std::string line; std::getline(lines, line);) CHECK(line.rfind("#warning", 0) == std::string::npos);
    CHECK(cs.find("\u2028") == std::string::npos);
    CHECK(cs.find("\u2029") == std::string::npos);
    CHECK(cs.find("#warning injected") != std::string::npos);  // there, escaped inside the comment
  }
}

TEST_CASE("a chart path with '--', a newline and a control character: outputs stay well-formed", "[provenance][cli]") {
  TempDir tmp;
  const std::string dir = tmp.file("we--ird\nname\x01");
  std::filesystem::create_directory(dir);
  const std::string chart = dir + "/ramp.xml";
  { std::ofstream(chart) << kRampChart; }
  const std::string out = tmp.file("out");
  const auto r = run_fbchart("run \"$(printf '" + tmp.path().string() + "/we--ird\\nname\\001/ramp.xml')\" --plot --out '" +
                             out + "'");
  REQUIRE(r.exit_code == 0);
  // The head: '#' lines only, up to the column names; the path in one of them, escaped.
  std::istringstream csv(file_contents(out + "/trace.csv"));
  std::string line;
  int comments = 0;
  while (std::getline(csv, line) && line.rfind("# ", 0) == 0) ++comments;
  CHECK(line == "time [s],w [rad/s]");
  CHECK(comments == 4);  // version, chart, parameters, status
  CHECK(file_contents(out + "/trace.csv").find("# chart: " + tmp.path().string() + "/we--ird\\nname\\x01/ramp.xml sha256:") !=
        std::string::npos);
  // The SVG parses as XML and carries the same head in its <metadata>.
  pugi::xml_document svg;
  REQUIRE(svg.load_file((out + "/plot.svg").c_str()));
  const std::string meta = svg.child("svg").child("metadata").text().get();
  CHECK(meta.find("# chart: " + tmp.path().string() + "/we--ird\\nname\\x01/ramp.xml sha256:") != std::string::npos);
  // And fbchart reads its own output again.
  const auto p = run_fbchart("plot '" + out + "/trace.csv' -o '" + tmp.file("again.svg") + "'");
  CHECK(p.exit_code == 0);
  pugi::xml_document again;
  CHECK(again.load_file(tmp.file("again.svg").c_str()));
}
