// Every loader and compiler error: reported at file:line:column, naming the
// element, with what would be right; all errors of a chart at once.
#include <catch2/catch.hpp>

#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

namespace {

struct ErrorCase {
  const char* what;
  const char* xml;
  const char* where;    // "line:column" expected in the first error
  const char* message;  // expected part of the first error's text
};

// The header every case shares: lines 1-3.
#define HEAD "<chart name=\"c\" baseClock=\"125us\">\n<runtimeGroups><group number=\"1\" sampling=\"1ms\"/></runtimeGroups>\n<blocks>\n"
#define TAIL "</blocks>\n</chart>\n"

const ErrorCase kCases[] = {
    {"malformed XML", HEAD "<block type=\"ADD\" name=\"a\">\n" TAIL, "5:3", "malformed XML: Start-end tags mismatch"},
    {"unknown element", HEAD "<blok type=\"ADD\" name=\"a\"/>\n" TAIL, "4:1",
     "<blok> inside <blocks>: unknown element; did you mean 'block'?"},
    {"unknown attribute", HEAD "<block type=\"ADD\" nme=\"a\"/>\n" TAIL, "4:19",
     "<block>: unknown attribute 'nme'; did you mean 'name'?"},
    {"unknown block type", HEAD "<block type=\"ADDD\" name=\"a\"/>\n" TAIL, "4:8",
     "unknown block type 'ADDD'; nearest: 'ADD'"},
    {"unknown pin", HEAD "<block type=\"INT\" name=\"a\"><pin name=\"XX\" value=\"1\"/></block>\n" TAIL, "4:28",
     "INT has no connector 'XX'; did you mean 'X'?"},
    {"pin set twice",
     HEAD "<block type=\"INT\" name=\"a\">\n<pin name=\"X\" value=\"1\"/>\n<pin name=\"X\" value=\"2\"/>\n</block>\n" TAIL,
     "6:1", "a.X is set twice (first at line 5)"},
    {"required input left open", HEAD "<block type=\"TEST_REQ\" name=\"a\"/>\n" TAIL, "4:1",
     "required input a.U (TEST_REQ REAL) is not connected"},
    {"duplicate instance name", HEAD "<block type=\"ADD\" name=\"a\"/>\n<block type=\"SUB\" name=\"a\"/>\n" TAIL, "5:1",
     "<block> 'a': the name is already used at line 4"},
    {"connection to a missing block",
     HEAD "<block type=\"ADD\" name=\"a\"><pin name=\"X1\" from=\"nope.Y\"/></block>\n" TAIL, "4:43",
     "no block or sub-chart 'nope' in chart 'c'"},
    {"connection to a missing output",
     HEAD "<block type=\"INT\" name=\"i\"/>\n<block type=\"ADD\" name=\"a\"><pin name=\"X1\" from=\"i.YY\"/></block>\n" TAIL,
     "5:43", "INT 'i' has no output 'YY'; did you mean 'Y'?"},
    {"connection from an input",
     HEAD "<block type=\"INT\" name=\"i\"/>\n<block type=\"ADD\" name=\"a\"><pin name=\"X1\" from=\"i.TI\"/></block>\n" TAIL,
     "5:43", "INT 'i' has no output 'TI'"},
    {"type mismatch",
     HEAD "<block type=\"INT\" name=\"i\"/>\n<block type=\"ADD\" name=\"a\"><pin name=\"X1\" from=\"i.QU\"/></block>\n" TAIL,
     "5:43", "type mismatch: 'i.QU' is BOOL, the input is REAL"},
    {"sampling time not a multiple of the base clock",
     "<chart name=\"c\" baseClock=\"125us\">\n<runtimeGroups><group number=\"1\" sampling=\"1.1ms\"/></runtimeGroups>\n"
     "<blocks/>\n</chart>\n",
     "2:34", "sampling time 1.1 ms is not a multiple of the base clock 125 µs; nearest: 1 ms or 1.125 ms"},
    {"sampling time zero",
     "<chart name=\"c\" baseClock=\"125us\">\n<runtimeGroups><group number=\"1\" sampling=\"0ms\"/></runtimeGroups>\n"
     "<blocks/>\n</chart>\n",
     "2:34", "sampling=\"0ms\" must be positive"},
    {"sampling time negative",
     "<chart name=\"c\" baseClock=\"125us\">\n<runtimeGroups><group number=\"1\" sampling=\"-1ms\"/></runtimeGroups>\n"
     "<blocks/>\n</chart>\n",
     "2:34", "sampling=\"-1ms\" must be positive"},
    {"sampling time without unit",
     "<chart name=\"c\" baseClock=\"125us\">\n<runtimeGroups><group number=\"1\" sampling=\"1\"/></runtimeGroups>\n"
     "<blocks/>\n</chart>\n",
     "2:34", "'1' has no unit; write a time such as 1ms"},
    {"unknown parameter",
     HEAD "<block type=\"INT\" name=\"i\"><pin name=\"TI\" param=\"Tii\"/></block>\n" TAIL, "4:43",
     "unknown parameter 'Tii'"},
    {"bad number", HEAD "<block type=\"INT\" name=\"i\"><pin name=\"TI\" value=\"0.1.2\"/></block>\n" TAIL, "4:43",
     "'0.1.2' is not a number"},
    {"not a number", HEAD "<block type=\"INT\" name=\"i\"><pin name=\"TI\" value=\"abc\"/></block>\n" TAIL, "4:43",
     "'abc' is not a number"},
    {"NaN written in a file", HEAD "<block type=\"INT\" name=\"i\"><pin name=\"X\" value=\"nan\"/></block>\n" TAIL,
     "4:42", "'nan' is not a finite number"},
    {"1e400 written in a file", HEAD "<block type=\"INT\" name=\"i\"><pin name=\"X\" value=\"1e400\"/></block>\n" TAIL,
     "4:42", "'1e400' is out of range"},
    {"REAL overflow", HEAD "<block type=\"INT\" name=\"i\"><pin name=\"X\" value=\"1e39\"/></block>\n" TAIL, "4:42",
     "outside the range of REAL"},
    {"REAL underflow to 0", HEAD "<block type=\"INT\" name=\"i\"><pin name=\"X\" value=\"1e-50\"/></block>\n" TAIL,
     "4:42", "'1e-50' is too small for a REAL, which would hold it as 0"},
    {"hexadecimal", HEAD "<block type=\"INT\" name=\"i\"><pin name=\"X\" value=\"0x10\"/></block>\n" TAIL, "4:42",
     "'0x10': numbers are decimal here"},
    {"wrong unit", HEAD "<block type=\"INT\" name=\"i\"><pin name=\"TI\" value=\"3 rad/s\"/></block>\n" TAIL, "4:43",
     "unit 'rad/s' does not measure the same as 'ms'"},
    {"bare number on a time connector", HEAD "<block type=\"INT\" name=\"i\"><pin name=\"TI\" value=\"10\"/></block>\n" TAIL,
     "4:43", "i.TI (INT REAL): '10' has no unit; TI is a time connector, which DCC reads in ms: write value=\"10ms\""},
    {"unit on a unitless pin", HEAD "<block type=\"MUL\" name=\"a\"><pin name=\"X1\" value=\"3ms\"/></block>\n" TAIL,
     "4:43", "unit 'ms' given for a value without unit"},
    {"value outside the block's range",
     HEAD "<block type=\"INT\" name=\"i\"><pin name=\"TI\" value=\"-1ms\"/></block>\n" TAIL, "4:43",
     "value -1 is outside the accepted range 0"},
    {"runtime group not defined", HEAD "<block type=\"ADD\" name=\"a\" group=\"7\"/>\n" TAIL, "4:28",
     "runtime group 7 is not defined; defined: 1 (1 ms)"},
    {"missing base clock",
     "<chart name=\"c\">\n<runtimeGroups><group number=\"1\" sampling=\"1ms\"/></runtimeGroups>\n<blocks/>\n</chart>\n",
     "1:1", "missing attribute 'baseClock'"},
    {"no runtime groups", "<chart name=\"c\" baseClock=\"1ms\">\n<blocks/>\n</chart>\n", "1:1", "no runtime groups"},
    {"group defined twice",
     "<chart name=\"c\" baseClock=\"1ms\">\n<runtimeGroups>\n<group number=\"1\" sampling=\"1ms\"/>\n"
     "<group number=\"1\" sampling=\"2ms\"/>\n</runtimeGroups>\n<blocks/>\n</chart>\n",
     "4:1", "runtime group 1 is defined twice"},
    {"seq out of range", HEAD "<block type=\"ADD\" name=\"a\" seq=\"3\"/>\n" TAIL, "4:28",
     "seq=3 but group 1 of chart 'c' runs only 1 block(s) here"},
    {"seq twice", HEAD "<block type=\"ADD\" name=\"a\" seq=\"1\"/>\n<block type=\"ADD\" name=\"b\" seq=\"1\"/>\n" TAIL,
     "5:28", "seq=1 is also given to 'a'"},
    {"bad instance name", HEAD "<block type=\"ADD\" name=\"1st-add\"/>\n" TAIL, "4:19", "'1st-add' is not a valid name"},
    {"output as a pin", HEAD "<block type=\"ADD\" name=\"a\"><pin name=\"Y\" value=\"1\"/></block>\n" TAIL, "4:28",
     "'Y' is an output of ADD"},
    {"pin with two sources",
     HEAD "<block type=\"ADD\" name=\"a\"><pin name=\"X1\" value=\"1\" param=\"p\"/></block>\n" TAIL, "4:28",
     "gives more than one of value, param, input or from"},
    {"unknown data type",
     "<chart name=\"c\" baseClock=\"1ms\">\n<parameters><param name=\"p\" type=\"FLOAT\" value=\"1\"/></parameters>\n"
     "<runtimeGroups><group number=\"1\" sampling=\"1ms\"/></runtimeGroups><blocks/>\n</chart>\n",
     "2:29", "unknown data type 'FLOAT'; valid: BOOL, INT, DINT, REAL, LREAL"},
    {"parameter type mismatch",
     "<chart name=\"c\" baseClock=\"1ms\">\n<parameters><param name=\"p\" type=\"INT\" value=\"1\"/></parameters>\n"
     "<runtimeGroups><group number=\"1\" sampling=\"1ms\"/></runtimeGroups><blocks>\n"
     "<block type=\"ADD\" name=\"a\"><pin name=\"X1\" param=\"p\"/></block>\n</blocks>\n</chart>\n",
     "4:43", "type mismatch: 'parameter p' is INT, the input is REAL"},
    {"unknown chart input", HEAD "<block type=\"ADD\" name=\"a\"><pin name=\"X1\" input=\"w\"/></block>\n" TAIL,
     "4:43", "the chart has no input 'w'"},
    {"wrong root element", "<chrt name=\"c\"/>\n", "1:1", "root element is <chrt>"},
};

}  // namespace

TEST_CASE("each loader and compiler error points at its line and column", "[engine][errors]") {
  for (const ErrorCase& c : kCases) {
    DYNAMIC_SECTION(c.what) {
      Diagnostics d;
      const auto compiled = compile_xml(c.xml, d);
      INFO(diag_text(d));
      CHECK_FALSE(compiled);
      REQUIRE(d.has_errors());
      const Diagnostic* first = nullptr;
      for (const auto& x : d.all())
        if (x.severity == Severity::Error) {
          first = &x;
          break;
        }
      REQUIRE(first);
      CHECK(first->str().rfind(std::string("test.xml:") + c.where + ": error: ", 0) == 0);
      CHECK_THAT(first->message, Catch::Contains(c.message));
    }
  }
}

TEST_CASE("all errors of a chart are reported at once", "[engine][errors]") {
  Diagnostics d;
  CHECK_FALSE(compile_xml(HEAD "<block type=\"ADDD\" name=\"a\"/>\n"
                               "<block type=\"INT\" name=\"b\"><pin name=\"XX\" value=\"1\"/></block>\n"
                               "<block type=\"ADD\" name=\"c\"><pin name=\"X1\" from=\"zz.Y\"/></block>\n" TAIL,
                          d));
  CHECK(d.error_count() == 3);
  const auto text = diag_text(d);
  CHECK_THAT(text, Catch::Contains("test.xml:4:") && Catch::Contains("test.xml:5:") && Catch::Contains("test.xml:6:"));
}

TEST_CASE("a runtime group in error does not hide the errors of its blocks", "[engine][errors]") {
  // Group 1's 300 µs is no multiple of 250 µs, group 2 reads a parameter that is not there: both are
  // said, and so are the blocks' own errors, in one check.
  Diagnostics d;
  CHECK_FALSE(compile_xml(R"(<chart name="g" baseClock="250us">
  <runtimeGroups><group number="1" sampling="300us"/><group number="2" sampling="Tnope"/></runtimeGroups>
  <blocks>
    <block type="ADDD" name="a" group="1"/>
    <block type="INT" name="b" group="2"><pin name="XX" value="1"/></block>
    <block type="ADD" name="c" group="3"/>
  </blocks>
</chart>
)",
                          d));
  const auto text = diag_text(d);
  INFO(text);
  CHECK(d.error_count() == 5);
  CHECK_THAT(text, Catch::Contains("test.xml:2:36: error: <group> 1: sampling time 300 µs is not a multiple of the base "
                                   "clock 250 µs"));
  CHECK_THAT(text, Catch::Contains("<group> 2: sampling=\"Tnope\" is neither a time"));
  CHECK_THAT(text, Catch::Contains("unknown block type 'ADDD'"));
  CHECK_THAT(text, Catch::Contains("INT has no connector 'XX'"));
  CHECK_THAT(text, Catch::Contains("<block> 'c': runtime group 3 is not defined"));
}

TEST_CASE("a block of an unknown type is one error, not one more for each that reads it", "[engine][errors]") {
  Diagnostics d;
  CHECK_FALSE(compile_xml(R"(<chart name="typo" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface><output name="w" from="shaft.OMEGA"/></interface>
  <blocks>
    <block type="MECH_RIGIDD" name="shaft" group="1"/>
    <block type="ADD" name="a" group="1"><pin name="X1" from="shaft.OMEGA"/><pin name="X2" from="nope.Y"/></block>
  </blocks>
</chart>
)",
                          d));
  const auto text = diag_text(d);
  INFO(text);
  CHECK(d.error_count() == 2);  // the type, and the block that is really not there
  CHECK_THAT(text, Catch::Contains("test.xml:5:12: error: <block> 'shaft': unknown block type 'MECH_RIGIDD'; nearest: "
                                   "'MECH_RIGID'"));
  CHECK_THAT(text, Catch::Contains("no block or sub-chart 'nope'"));
  CHECK_THAT(text, !Catch::Contains("no block or sub-chart 'shaft'"));
}
